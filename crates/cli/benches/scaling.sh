#!/usr/bin/env bash
# Scaling benchmark (issue 6): localize n = 1,000, 10,000, 100,000 nodes at
# the density of n = 200 in the 100×100 square (r = 30, δ = ε = 0.2) with
# `afala simulate --side`, one process per n, reporting the localization
# time (from the summary line), wall time and peak memory (GNU time), and
# draws docs/figures/scaling.svg.
#
# Usage: crates/cli/benches/scaling.sh [N ...]   (default 1000 10000 100000)
set -euo pipefail
cd "$(dirname "$0")/../../.."
cargo build -q --release -p afala-cli
ns=("${@:-1000 10000 100000}")
[ $# -gt 0 ] || ns=(1000 10000 100000)
rows=()
echo "| n | side | localized | flips | localization time (s) | wall (s) | peak RSS (MB) | µs per node |"
echo "|---|---|---|---|---|---|---|---|"
for n in "${ns[@]}"; do
  side=$(python3 -c "print(round(100*($n/200)**0.5, 3))")
  log=$(mktemp)
  /usr/bin/time -f "%e %M" -o "$log.time" ./target/release/afala simulate --nodes "$n" --radius 30 --delta 0.2 \
      --side "$side" --seed 1 --json /dev/null > /dev/null 2> "$log"
  summary=$(grep -m1 '^afala on' "$log")
  ms=$(sed -E 's/.* ([0-9.]+) ms \(metrics.*$/\1/' <<<"$summary")
  loc=$(sed -E 's/.*localized ([0-9]+\/[0-9]+).*/\1/' <<<"$summary")
  flips=$(sed -E 's/.*flips ([0-9]+).*/\1/' <<<"$summary")
  read -r wall kb < "$log.time"
  secs=$(python3 -c "print(round($ms/1000, 3))")
  mb=$(python3 -c "print(round($kb/1024, 1))")
  per=$(python3 -c "print(round($ms*1000/$n, 1))")
  echo "| $n | $side | $loc | $flips | $secs | $wall | $mb | $per |"
  rows+=("$n:$secs:$mb")
  rm -f "$log" "$log.time"
done
mkdir -p docs/figures
cargo run -q --release -p afala-experiments --bin scaling_chart -- docs/figures/scaling.svg "${rows[@]}"
echo "chart: docs/figures/scaling.svg"
