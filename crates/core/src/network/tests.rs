use super::*;
use crate::Measurement;

fn e(a: NodeId, b: NodeId, distance: f64) -> Edge {
    Edge { a, b, distance }
}

fn triangle() -> Vec<Edge> {
    vec![e(0, 1, 10.0), e(1, 2, 11.0), e(2, 0, 12.0)]
}

#[test]
fn builds_sorted_symmetric_rows() {
    let net = Network::new(4, 0.1, &[e(3, 0, 5.0), e(0, 2, 4.0), e(1, 0, 3.0)]).unwrap();
    assert_eq!(net.len(), 4);
    assert_eq!(net.edge_count(), 3);
    assert_eq!(net.neighbors(0), &[(1, 3.0), (2, 4.0), (3, 5.0)]);
    assert_eq!(net.neighbors(3), &[(0, 5.0)]);
    assert_eq!(net.distance(3, 0), Some(5.0));
    assert_eq!(net.distance(1, 2), None);
    assert_eq!(net.distance(9, 0), None);
    assert!(net.try_neighbors(4).is_none());
    assert_eq!(net.degree(17), 0);
    assert_eq!(net.max_neighbor_distance(0), Some(5.0));
    assert_eq!(net.max_distance(), Some(5.0));
    let edges: Vec<Edge> = net.edges().collect();
    assert_eq!(edges, vec![e(0, 1, 3.0), e(0, 2, 4.0), e(0, 3, 5.0)]);
}

#[test]
fn isolated_nodes_and_no_edges_are_fine() {
    let net = Network::new(3, 0.0, &[]).unwrap();
    assert_eq!(net.edge_count(), 0);
    assert!(net.neighbors(2).is_empty());
    assert_eq!(net.max_neighbor_distance(1), None);
    assert_eq!(net.max_distance(), None);
    assert!(!net.is_empty());
}

#[test]
fn exact_duplicates_are_merged_in_either_orientation() {
    let mut edges = triangle();
    edges.push(e(1, 0, 10.0));
    edges.push(e(0, 1, 10.0));
    let net = Network::new(3, 0.1, &edges).unwrap();
    assert_eq!(net.edge_count(), 3);
    assert_eq!(net.neighbors(0), &[(1, 10.0), (2, 12.0)]);
}

#[test]
fn rejects_each_bad_bound() {
    for (eps, ok) in [
        (-0.1, false),
        (f64::NAN, false),
        (f64::INFINITY, false),
        (0.0, true),
    ] {
        let r = Network::new(3, eps, &triangle());
        assert_eq!(r.is_ok(), ok, "eps = {eps}");
        if !ok {
            assert!(matches!(r, Err(NetworkError::BadBound { name: "eps", .. })));
        }
    }
    let r = Network::with_bound(
        3,
        ErrorBound::Motion {
            e_max: 0.1,
            d_max: -1.0,
        },
        &triangle(),
    );
    assert!(matches!(r, Err(NetworkError::BadBound { name: "d_max", value }) if value == -1.0));
    let r = Network::with_bound(
        3,
        ErrorBound::Motion {
            e_max: f64::NAN,
            d_max: 0.0,
        },
        &triangle(),
    );
    assert!(matches!(
        r,
        Err(NetworkError::BadBound { name: "e_max", .. })
    ));
    let r = Network::with_bound(
        3,
        ErrorBound::Motion {
            e_max: f64::MAX,
            d_max: f64::MAX,
        },
        &triangle(),
    );
    assert!(matches!(r, Err(NetworkError::BadBound { name: "eps", .. })));
}

#[test]
fn rejects_node_counts() {
    assert_eq!(Network::new(0, 0.1, &[]), Err(NetworkError::Empty));
    assert!(matches!(
        Network::new(usize::MAX, 0.1, &[]),
        Err(NetworkError::TooManyNodes {
            nodes: usize::MAX,
            ..
        })
    ));
}

#[test]
fn rejects_unknown_ids_naming_the_edge() {
    let mut edges = triangle();
    edges.push(e(1, 7, 3.0));
    assert_eq!(
        Network::new(3, 0.1, &edges),
        Err(NetworkError::UnknownNode {
            index: 3,
            a: 1,
            b: 7,
            unknown: 7,
            nodes: 3
        })
    );
    let edges = vec![e(usize::MAX, 0, 1.0)];
    assert!(matches!(
        Network::new(3, 0.1, &edges),
        Err(NetworkError::UnknownNode {
            index: 0,
            unknown: usize::MAX,
            ..
        })
    ));
}

#[test]
fn rejects_self_edges() {
    let mut edges = triangle();
    edges.insert(1, e(2, 2, 0.0));
    assert_eq!(
        Network::new(3, 0.1, &edges),
        Err(NetworkError::SelfEdge { index: 1, node: 2 })
    );
}

#[test]
fn rejects_bad_distances() {
    for d in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY, -1e-9] {
        let mut edges = triangle();
        edges.push(e(0, 1, d));
        match Network::new(3, 0.1, &edges) {
            Err(NetworkError::BadDistance {
                index: 3,
                a: 0,
                b: 1,
                distance,
            }) => {
                assert!(distance.is_nan() == d.is_nan());
            }
            other => panic!("distance {d}: {other:?}"),
        }
    }
    // Zero is a valid (if useless) measurement.
    assert!(Network::new(2, 0.1, &[e(0, 1, 0.0)]).is_ok());
}

#[test]
fn rejects_distances_beyond_the_input_limit_naming_the_edge() {
    let mut edges = triangle();
    edges.push(e(2, 1, 1e300));
    let err = Network::new(3, 0.1, &edges).unwrap_err();
    assert_eq!(
        err,
        NetworkError::DistanceTooLarge {
            index: 3,
            a: 2,
            b: 1,
            distance: 1e300,
            max: afala_geom::MAX_VALUE,
        }
    );
    // Named, and short: not the 301 digits of `{}`.
    assert_eq!(
        err.to_string(),
        "edge 3 (2, 1) has distance 1e300: it must be at most 1e150"
    );
    assert!(Network::new(2, 0.1, &[e(0, 1, afala_geom::MAX_VALUE)]).is_ok());
}

#[test]
fn from_distances_is_new_without_edge_literals() {
    let triples = [(0, 1, 10.0), (1, 2, 11.0), (2, 0, 12.0)];
    assert_eq!(
        Network::from_distances(3, 0.1, triples),
        Network::new(3, 0.1, &triangle())
    );
    assert!(matches!(
        Network::from_distances(3, 0.1, [(0, 1, f64::NAN)]),
        Err(NetworkError::BadDistance { index: 0, .. })
    ));
}

#[test]
fn an_error_model_replaces_eps() {
    let json = r#"{"nodes":3,"error_model":{"law":{"affine":{"a":0.1,"b":0.01}}},
        "edges":[{"a":0,"b":1,"distance":10.0},{"a":1,"b":2,"distance":20.0},
        {"a":0,"b":2,"distance":15.0,"eps":0.05}]}"#;
    let spec: NetworkSpec = serde_json::from_str(json).unwrap();
    let net = Network::from_spec(&spec).unwrap();
    // ε is the largest deviation the model allows from a plain reading:
    // here on the longest one, 20 (its interval reaches (20 + 0.1) / 0.99).
    let Some(Measurement::Interval([_, hi])) = net.measurement(1, 2) else {
        panic!("the model gives an interval")
    };
    assert_eq!(net.eps(), hi - 20.0);
    // Every plain edge keeps the model's interval, the own bound its own.
    let Some(Measurement::Interval([lo, hi])) = net.measurement(0, 2) else {
        panic!("an own bound gives an interval")
    };
    assert!((lo - 14.95).abs() < 1e-12 && (hi - 15.05).abs() < 1e-12);
    // Written back with that ε, the network reads the same.
    let again = serde_json::to_string(&net.to_spec()).unwrap();
    let back = Network::from_spec(&serde_json::from_str(&again).unwrap()).unwrap();
    assert_eq!(back, net);
    // Without a model, a bound is still required.
    let bare = r#"{"nodes":2,"edges":[{"a":0,"b":1,"distance":5.0}]}"#;
    assert!(serde_json::from_str::<NetworkSpec>(bare).is_err());
}

#[test]
fn rejects_conflicting_duplicates_naming_both() {
    let mut edges = triangle();
    edges.push(e(2, 1, 11.5));
    edges.push(e(0, 1, 9.0));
    // The first repeat in input order is reported.
    assert_eq!(
        Network::new(3, 0.1, &edges),
        Err(NetworkError::ConflictingEdge {
            index: 3,
            first: 1,
            a: 2,
            b: 1,
            distance: 11.5,
            previous: 11.0
        })
    );
    let msg = Network::new(3, 0.1, &edges).unwrap_err().to_string();
    assert!(
        msg.contains("edge 3 (2, 1)") && msg.contains("edge 1"),
        "{msg}"
    );
}

#[test]
fn per_edge_errors_come_in_input_order() {
    // The self edge at 0 is reported before the unknown id at 1.
    let edges = vec![e(1, 1, 1.0), e(0, 9, 1.0)];
    assert!(matches!(
        Network::new(3, 0.1, &edges),
        Err(NetworkError::SelfEdge { index: 0, .. })
    ));
}

#[test]
fn serde_round_trip() {
    let net = Network::new(4, 0.25, &[e(3, 0, 5.5), e(0, 2, 4.0), e(1, 0, 3.0)]).unwrap();
    let json = serde_json::to_string(&net.to_spec()).unwrap();
    assert!(json.contains("\"eps\":0.25"), "{json}");
    let spec: NetworkSpec = serde_json::from_str(&json).unwrap();
    assert_eq!(spec, net.to_spec());
    assert_eq!(Network::from_spec(&spec).unwrap(), net);

    let motion = Network::with_bound(
        2,
        ErrorBound::Motion {
            e_max: 0.1,
            d_max: 0.4,
        },
        &[e(0, 1, 7.0)],
    )
    .unwrap();
    let json = serde_json::to_string(&motion.to_spec()).unwrap();
    let back = Network::from_spec(&serde_json::from_str(&json).unwrap()).unwrap();
    assert_eq!(back, motion);
    assert_eq!(
        back.bound(),
        ErrorBound::Motion {
            e_max: 0.1,
            d_max: 0.4
        }
    );
}

#[test]
fn json_input_errors_are_errors() {
    let bad = [
        r#"{"nodes":3,"eps":0.1,"edges":[{"a":0,"b":-1,"distance":1.0}]}"#,
        r#"{"nodes":3,"eps":0.1,"edges":[{"a":0,"b":1,"distance":NaN}]}"#,
        r#"{"nodes":3,"edges":[]}"#,
        r#"{"nodes":3,"eps":"x","edges":[]}"#,
        r#"[1,2,3]"#,
    ];
    for text in bad {
        assert!(serde_json::from_str::<NetworkSpec>(text).is_err(), "{text}");
    }
    let spec: NetworkSpec =
        serde_json::from_str(r#"{"nodes":2,"eps":-1,"edges":[{"a":0,"b":1,"distance":1.0}]}"#)
            .unwrap();
    assert!(matches!(
        Network::from_spec(&spec),
        Err(NetworkError::BadBound { .. })
    ));
}

#[test]
fn per_edge_bounds_in_json() {
    let text = r#"{"nodes":4,"eps":0.1,"edges":[{"a":0,"b":1,"distance":10.0},{"a":1,"b":2,"distance":8.0,"eps":0.5},{"a":2,"b":3,"distance":6.0,"below":2.0,"above":0.1},{"a":0,"b":3,"distance":7.0,"interval":[6.5,7.2]}]}"#;
    let spec: NetworkSpec = serde_json::from_str(text).unwrap();
    let net = Network::from_spec(&spec).unwrap();
    assert_eq!(net.measurement(1, 0), Some(Measurement::Reading(10.0)));
    assert_eq!(
        net.measurement(2, 1),
        Some(Measurement::Interval([7.5, 8.5]))
    );
    assert_eq!(
        net.measurement(3, 2),
        Some(Measurement::Interval([4.0, 6.1]))
    );
    assert_eq!(
        net.measurement(0, 3),
        Some(Measurement::Interval([6.5, 7.2]))
    );
    assert_eq!(net.measurement(0, 2), None);
    // L_i: the largest lower end (d̂ − ε for plain edges).
    assert_eq!(net.max_neighbor_lower(0), Some(10.0 - 0.1));
    assert_eq!(net.max_neighbor_lower(3), Some(6.5));
    // The bounds survive the round trip as given.
    assert_eq!(Network::from_spec(&net.to_spec()).unwrap(), net);
    // A network without own bounds stores nothing and reads as before.
    let plain = Network::new(3, 0.1, &triangle()).unwrap();
    assert!(!plain.has_edge_bounds());
    assert_eq!(plain.measurement(0, 1), Some(Measurement::Reading(10.0)));
}

#[test]
fn motion_widens_every_own_bound() {
    let bound = ErrorBound::Motion {
        e_max: 0.1,
        d_max: 0.4,
    };
    let edges = [EdgeSpec::with_bound(
        e(0, 1, 10.0),
        EdgeBound::Skewed {
            below: 1.0,
            above: 0.0,
        },
    )];
    let net = Network::from_edges(2, bound, &edges).unwrap();
    assert_eq!(
        net.measurement(0, 1),
        Some(Measurement::Interval([8.6, 10.4]))
    );
}

#[test]
fn bad_edge_bounds_name_the_edge() {
    let bad = [
        (
            r#"{"a":0,"b":1,"distance":1.0,"interval":[2.0,1.0]}"#,
            "edge 1 (0, 1)",
        ),
        (
            r#"{"a":0,"b":1,"distance":1.0,"eps":-0.5}"#,
            "must not be negative",
        ),
        (
            r#"{"a":0,"b":1,"distance":1.0,"below":0.5}"#,
            "at most one bound",
        ),
        (
            r#"{"a":0,"b":1,"distance":1.0,"eps":0.5,"above":0.5}"#,
            "at most one bound",
        ),
        (
            r#"{"a":0,"b":1,"distance":1.0,"interval":[-1.0,1.0]}"#,
            "must not be negative",
        ),
    ];
    for (edge, needle) in bad {
        let text =
            format!(r#"{{"nodes":2,"eps":0.1,"edges":[{{"a":0,"b":1,"distance":1.0}},{edge}]}}"#);
        let spec: NetworkSpec = serde_json::from_str(&text).unwrap();
        let err = Network::from_spec(&spec).unwrap_err();
        assert!(
            matches!(err, NetworkError::BadEdgeBound { index: 1, .. }),
            "{edge}: {err}"
        );
        assert!(err.to_string().contains(needle), "{edge}: {err}");
    }
    // A misspelt bound is an error, not ignored.
    let text = r#"{"nodes":2,"eps":0.1,"edges":[{"a":0,"b":1,"distance":1.0,"epsilon":0.5}]}"#;
    assert!(serde_json::from_str::<NetworkSpec>(text).is_err());
    // The same edge twice with different bounds.
    let edges = [
        EdgeSpec::with_bound(e(0, 1, 5.0), EdgeBound::Eps(0.2)),
        EdgeSpec::from(e(1, 0, 5.0)),
    ];
    assert_eq!(
        Network::from_edges(2, ErrorBound::Eps { eps: 0.1 }, &edges),
        Err(NetworkError::ConflictingBound { index: 1, first: 0 })
    );
}

/// A 3-D network with altitudes: each edge's interval is the horizontal one
/// of its 3-D interval (± eps here), the estimate the horizontal reading,
/// Theorem 1's lower bounds shrink by each node's largest height
/// difference, and `to_spec` gives the input back.
#[test]
fn altitudes_make_the_readings_horizontal() {
    let json = r#"{"nodes":3,"eps":0.1,"ranges":[12.0,12.0,12.0],
        "altitudes":[{"h":0.0,"eps":0.2},{"h":6.0,"eps":0.2},{"h":0.0,"eps":0.0}],
        "edges":[{"a":0,"b":1,"distance":10.0},{"a":0,"b":2,"distance":5.0}]}"#;
    let spec: NetworkSpec = serde_json::from_str(json).unwrap();
    let net = Network::from_spec(&spec).unwrap();
    let Some(Measurement::Interval([lo, hi])) = net.measurement(0, 1) else {
        panic!("an interval")
    };
    // Δh ∈ [5.6, 6.4]: g ∈ [√(9.9² − 6.4²), √(10.1² − 5.6²)].
    assert!(lo <= (9.9f64 * 9.9 - 6.4 * 6.4).sqrt() && lo > 7.55 - 1e-3);
    assert!(hi >= (10.1f64 * 10.1 - 5.6 * 5.6).sqrt() && hi < 8.41);
    assert!((net.distance(0, 1).unwrap() - 8.0).abs() < 1e-12);
    // M_1 = 6.4 + … : the range Theorem 1 uses is below √(12² − 6.4²).
    let m1 = 6.4;
    assert!(net.range(1).unwrap() <= (144.0f64 - m1 * m1).sqrt());
    // L_0 from the 3-D lower end 9.9 with M_0 = 6.4.
    assert!(net.max_neighbor_lower(0).unwrap() <= (9.9f64 * 9.9 - 6.4 * 6.4).sqrt());
    assert_eq!(net.to_spec(), spec);
    assert_eq!(Network::from_spec(&net.to_spec()).unwrap(), net);
}

#[test]
fn bad_altitudes_name_the_node_or_the_edge() {
    let build = |alt: &str, d: f64| {
        let json = format!(
            r#"{{"nodes":2,"eps":0.1,"altitudes":{alt},"edges":[{{"a":0,"b":1,"distance":{d}}}]}}"#
        );
        Network::from_spec(&serde_json::from_str(&json).unwrap())
    };
    assert!(matches!(
        build(r#"[{"h":0,"eps":0.1},{"h":1,"eps":-0.5}]"#, 5.0),
        Err(NetworkError::BadAltitude { node: 1, .. })
    ));
    assert!(matches!(
        build(r#"[{"h":0,"eps":0.1}]"#, 5.0),
        Err(NetworkError::AltitudeCount { given: 1, nodes: 2 })
    ));
    let err = build(r#"[{"h":0,"eps":0.1},{"h":9,"eps":0.1}]"#, 5.0).unwrap_err();
    assert!(matches!(
        err,
        NetworkError::InconsistentEdge { a: 0, b: 1, .. }
    ));
    assert!(
        err.to_string()
            .starts_with("edge 0-1: the 3-D reading allows at most 5.1")
    );
    // Unknown fields in an altitude are refused.
    let bad: Result<NetworkSpec, _> =
        serde_json::from_str(r#"{"nodes":1,"eps":0.1,"altitudes":[{"h":0,"e":0.1}],"edges":[]}"#);
    assert!(bad.is_err());
}
