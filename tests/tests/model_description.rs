//! The committed `modelDescription/<id>.xml` must equal what the variable table
//! generates, so that a change of the table shows up in review (DESIGN.md, "One source
//! of truth").

use castfmu::pack::{committed_description_path, fmus, UPDATE_COMMAND};
use castfmu_tests::workspace_root;

#[test]
fn committed_descriptions_are_current() {
    let root = workspace_root();
    let mut stale = Vec::new();
    for spec in fmus() {
        let path = committed_description_path(&root, spec.model_identifier);
        let generated = spec.model_description();
        match std::fs::read_to_string(&path) {
            Ok(committed) if committed == generated => {}
            Ok(committed) => {
                let line = committed
                    .lines()
                    .zip(generated.lines())
                    .position(|(a, b)| a != b)
                    .map_or_else(
                        || "lengths differ".to_string(),
                        |k| format!("first difference at line {}", k + 1),
                    );
                stale.push(format!("{} is stale ({line})", path.display()));
            }
            Err(e) => stale.push(format!("{} cannot be read: {e}", path.display())),
        }
    }
    assert!(
        stale.is_empty(),
        "{}\nrefresh with: {UPDATE_COMMAND}",
        stale.join("\n")
    );
}
