//! dhgen's least-squares estimate against an independent one: Pinocchio's
//! RNEA as the regressor, numpy's rank for the base columns and numpy's
//! least squares (`tests/fixtures/identify_peer.py`, which wrote
//! `ur5_identification.json` from the committed recording).

use dhgen_generated::ur5;
use dhgen_identification::Recording;
use dhgen_identification::estimate::{Method, estimate, observation};
use dhgen_identification::filter::{Preprocess, prepare};

#[test]
fn the_ols_estimate_matches_pinocchio_and_numpy() {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/../tests/fixtures");
    let text = std::fs::read_to_string(format!("{dir}/ur5_recording.csv")).unwrap();
    let limits = ur5::LIMITS;
    let rec = Recording::parse(&text, "ur5_recording.csv", 6, &limits).unwrap();
    let json: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(format!("{dir}/ur5_identification.json")).unwrap(),
    )
    .unwrap();
    let peer_columns: Vec<usize> = json["independent"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_u64().unwrap() as usize)
        .collect();
    assert_eq!(peer_columns, ur5::BASE_PARAM_INDICES, "the base columns");
    let peer: Vec<f64> = json["beta"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_f64().unwrap())
        .collect();
    assert_eq!(json["samples"].as_u64(), Some(rec.len() as u64));
    // The recording carries q' and q'': used as they are.
    let data = prepare(&rec, &Preprocess::default()).unwrap();
    assert_eq!(data.len(), rec.len());
    let obs = observation(&dhgen_generated::Ur5, &ur5::BASE_PARAM_INDICES, &data);
    let e = estimate(&obs, Method::Ols, &ur5::base_params(&ur5::PARAMS)).unwrap();
    let big = peer.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    for (j, (a, b)) in e.beta.iter().zip(&peer).enumerate() {
        assert!(
            (a - b).abs() <= 1e-8 * b.abs().max(1e-3 * big),
            "{}: dhgen {a}, peer {b}",
            ur5::BASE_PARAM_NAMES[j]
        );
    }
}
