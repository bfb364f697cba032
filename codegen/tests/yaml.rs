//! Every description in robots/ written back as YAML reads back (through the
//! parser, an independent path) to the same checked robot, with quoting
//! that survives awkward names.

use dhgen_codegen::yaml::to_yaml;

#[test]
fn every_robot_round_trips_through_the_writer() {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/../robots");
    let mut seen = 0;
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_none_or(|e| e != "yaml") {
            continue;
        }
        let loaded = dhgen_codegen::load(&path).unwrap();
        let text = to_yaml(&loaded.robot);
        let again = dhgen_codegen::parse("written.yaml", &text)
            .unwrap_or_else(|e| panic!("{}: {e}\n{text}", path.display()));
        assert_eq!(again.robot, loaded.robot, "{}", path.display());
        seen += 1;
    }
    assert!(seen >= 10, "{seen} robots");
}

#[test]
fn names_and_descriptions_are_quoted() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../robots/planar2.yaml");
    let mut robot = dhgen_codegen::load(path).unwrap().robot;
    robot.description = "a \"quoted\" text: with # and \\ and\nnew lines".into();
    robot.joints[0].name = "- not: a list".into();
    let again = dhgen_codegen::parse("written.yaml", &to_yaml(&robot)).unwrap();
    assert_eq!(again.robot, robot);
}
