//! Replays every committed seed (corpus/TARGET/*) and every regression input (regress/TARGET/*)
//! through its target's checks, so a plain `cargo test` in fuzz/ re-runs each crash ever found.
//! A target folder with no file is a failure: the seeds are part of the test.

use std::path::Path;

fn replay(target: &str, run: fn(&[u8])) {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut count = 0;
    for dir in ["corpus", "regress"] {
        let Ok(entries) = std::fs::read_dir(root.join(dir).join(target)) else { continue };
        let mut files: Vec<_> = entries.map(|e| e.expect("a directory entry").path()).collect();
        files.sort();
        for f in files {
            let bytes = std::fs::read(&f).expect("a readable input");
            eprintln!("replay {}", f.display());
            run(&bytes);
            count += 1;
        }
    }
    assert!(count > 0, "no seed or regression input for target {target}");
}

#[test]
fn pixel() {
    replay("pixel", luz_fuzz::pixel::run);
}

#[test]
fn dlist() {
    replay("dlist", luz_fuzz::dlist::run);
}

#[test]
fn teximage() {
    replay("teximage", luz_fuzz::teximage::run);
}
