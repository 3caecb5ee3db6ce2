//! The FMU state of the seatvib models: a fixed number of f64s, little-endian, as
//! `Model::save_state` writes and `Model::load_state` reads them.

/// Appends `values` to `out` as little-endian f64s.
pub fn save_f64s<'a>(out: &mut Vec<u8>, values: impl IntoIterator<Item = &'a f64>) {
    for v in values {
        out.extend_from_slice(&v.to_le_bytes());
    }
}

/// Reads exactly `N` finite little-endian f64s from `bytes`.
///
/// Errors: `"<who> state must be <8 N> bytes (<layout>), got <len>"` for a wrong length,
/// `"<who> state entry <i> is not finite"` for a NaN or infinite entry.
pub fn load_f64s<const N: usize>(
    bytes: &[u8],
    who: &str,
    layout: &str,
) -> Result<[f64; N], String> {
    if bytes.len() != 8 * N {
        return Err(format!(
            "{who} state must be {} bytes ({layout}), got {}",
            8 * N,
            bytes.len()
        ));
    }
    let mut numbers = [0.0; N];
    for (i, (chunk, slot)) in bytes.chunks_exact(8).zip(&mut numbers).enumerate() {
        let mut raw = [0u8; 8];
        raw.copy_from_slice(chunk);
        let value = f64::from_le_bytes(raw);
        if !value.is_finite() {
            return Err(format!("{who} state entry {i} is not finite"));
        }
        *slot = value;
    }
    Ok(numbers)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn round_trip_and_errors() {
        let mut out = Vec::new();
        save_f64s(&mut out, &[1.5, -0.0, f64::MIN_POSITIVE]);
        assert_eq!(out.len(), 24);
        assert_eq!(&out[..8], &1.5f64.to_le_bytes());
        let back: [f64; 3] = load_f64s(&out, "test", "3 f64").expect("valid");
        assert_eq!(
            back.map(f64::to_bits),
            [1.5, -0.0, f64::MIN_POSITIVE].map(f64::to_bits)
        );
        assert_eq!(
            load_f64s::<4>(&out, "vehicle", "4 f64").unwrap_err(),
            "vehicle state must be 32 bytes (4 f64), got 24"
        );
        out[8..16].copy_from_slice(&f64::NAN.to_le_bytes());
        assert_eq!(
            load_f64s::<3>(&out, "plant", "x").unwrap_err(),
            "plant state entry 1 is not finite"
        );
    }
}
