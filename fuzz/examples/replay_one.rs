//! Runs one input file through a target without libFuzzer: `cargo run --release --example
//! replay_one -- TARGET FILE` (a panic shows the failing property with its message).
fn main() {
    let args: Vec<String> = std::env::args().collect();
    let [_, target, file] = &args[..] else {
        eprintln!("usage: replay_one TARGET FILE");
        std::process::exit(2);
    };
    let bytes = std::fs::read(file).expect("a readable input");
    match target.as_str() {
        "pixel" => luz_fuzz::pixel::run(&bytes),
        "dlist" => luz_fuzz::dlist::run(&bytes),
        "teximage" => luz_fuzz::teximage::run(&bytes),
        _ => {
            eprintln!("unknown target {target}");
            std::process::exit(2);
        }
    }
}
