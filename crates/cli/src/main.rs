//! The `afala` command line: `check`, `simulate`, `localize`, `sweep`, `track`.
//!
//! Each subcommand lives in its own module with an `Args` struct and a
//! `run` function; this file only dispatches and turns errors into messages.

#![forbid(unsafe_code)]

use std::process::ExitCode;

use clap::{Parser, Subcommand};

mod check;
mod faults;
mod localize;
mod simulate;
mod sweep;
mod track;

/// Anchor-free localization of micro-UAV networks that never flips a node.
#[derive(Debug, Parser)]
#[command(name = "afala", version, about, long_about = None)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Decide single local configurations: JSON Lines on stdin, one verdict per line on stdout.
    Check(check::Args),
    /// Simulate one random network, localize it, report metrics and draw it.
    Simulate(simulate::Args),
    /// Localize a measured network read from a JSON file.
    Localize(localize::Args),
    /// Run one of the paper's parameter sweeps (Fig. 5-8) for every method.
    Sweep(sweep::Args),
    /// Track a moving swarm: JSON Lines of epochs in, one localization per epoch out.
    Track(track::Args),
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Check(args) => check::run(args),
        Command::Simulate(args) => simulate::run(args),
        Command::Localize(args) => localize::run(args),
        Command::Sweep(args) => sweep::run(args),
        Command::Track(args) => track::run(args),
    };
    match result {
        Ok(code) => code,
        Err(message) => {
            eprintln!("afala: {message}");
            ExitCode::from(2)
        }
    }
}
