//! Writes `python/src/seatvib/data/ports.json` (the seat and actuator ports for the Python
//! front) from `seatvib_fmu_shared::ports`: `cargo run -p seatvib-fmu-shared --example
//! write_ports_json`.

use std::path::Path;

fn main() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../..")
        .join(seatvib_fmu_shared::ports::PORTS_JSON_PATH);
    if let Err(e) = std::fs::create_dir_all(path.parent().expect("a file path"))
        .and_then(|()| std::fs::write(&path, seatvib_fmu_shared::ports::ports_json()))
    {
        eprintln!("cannot write {}: {e}", path.display());
        std::process::exit(1);
    }
    println!("wrote {}", path.display());
}
