//! The serialized FMU state: a versioned, checksummed little-endian byte layout.
//!
//! ```text
//! magic        8 bytes  "SEATVIB\x02"
//! version      u32      FORMAT_VERSION
//! guid hash    u64      FNV-1a of the GUID: bytes of another FMU are refused
//! interface    u32      Interface::code (0 ModelExchange, 1 CoSimulation)
//! state        u32      State::code (the state's index, not its bit: room for FMI 3.0)
//! time         f64      communication time
//! start_time   f64
//! stop flag    u8       0: no stop time, 1: stop time follows
//! stop_time    f64
//! n_values     u32      must equal the FMU's number of variables
//! values       n * f64
//! model flag   u8       0: model not built yet, 1: model bytes follow
//! n_model      u32
//! model bytes  n_model bytes (Model::save_state)
//! checksum     u64      FNV-1a of everything above
//! ```

use crate::instance::{Instance, Snapshot};
use crate::machine::{Interface, State};
use crate::model::Model;
use crate::vars::{fnv1a64, FNV_OFFSET};

const MAGIC: &[u8; 8] = b"SEATVIB\x02";
/// Version of the byte layout; bytes of another version are refused. Version 1 stored the
/// CS state as a u8 bit flag and no interface; version 2 stores both as u32 codes.
pub const FORMAT_VERSION: u32 = 2;

/// Serializes a snapshot.
pub fn serialize<M: Model>(snapshot: &Snapshot<M>) -> Vec<u8> {
    let mut out = Vec::with_capacity(64 + 8 * snapshot.values.len());
    out.extend_from_slice(MAGIC);
    out.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
    out.extend_from_slice(&snapshot.guid_hash.to_le_bytes());
    out.extend_from_slice(&snapshot.interface.code().to_le_bytes());
    out.extend_from_slice(&snapshot.state.code().to_le_bytes());
    out.extend_from_slice(&snapshot.time.to_le_bytes());
    out.extend_from_slice(&snapshot.start_time.to_le_bytes());
    out.push(u8::from(snapshot.stop_time.is_some()));
    out.extend_from_slice(&snapshot.stop_time.unwrap_or(0.0).to_le_bytes());
    out.extend_from_slice(&(snapshot.values.len() as u32).to_le_bytes());
    for v in &snapshot.values {
        out.extend_from_slice(&v.to_le_bytes());
    }
    // A model built from parameters that changed since is not saved: it is rebuilt from the
    // saved values when the state is used.
    let model = snapshot.model.as_ref().filter(|_| !snapshot.model_stale);
    let mut model_bytes = Vec::new();
    if let Some(model) = model {
        model.save_state(&mut model_bytes);
    }
    out.push(u8::from(model.is_some()));
    out.extend_from_slice(&(model_bytes.len() as u32).to_le_bytes());
    out.extend_from_slice(&model_bytes);
    let checksum = fnv1a64(FNV_OFFSET, &out);
    out.extend_from_slice(&checksum.to_le_bytes());
    out
}

struct Reader<'a> {
    bytes: &'a [u8],
    at: usize,
}

impl<'a> Reader<'a> {
    fn take(&mut self, n: usize) -> Result<&'a [u8], String> {
        let end = self.at.checked_add(n).filter(|&e| e <= self.bytes.len());
        match end {
            Some(end) => {
                let s = &self.bytes[self.at..end];
                self.at = end;
                Ok(s)
            }
            None => Err(format!(
                "truncated: needs {} more bytes at offset {}",
                n, self.at
            )),
        }
    }
    fn u8(&mut self) -> Result<u8, String> {
        Ok(self.take(1)?[0])
    }
    fn u32(&mut self) -> Result<u32, String> {
        Ok(u32::from_le_bytes(
            self.take(4)?.try_into().expect("4 bytes"),
        ))
    }
    fn u64(&mut self) -> Result<u64, String> {
        Ok(u64::from_le_bytes(
            self.take(8)?.try_into().expect("8 bytes"),
        ))
    }
    fn f64(&mut self) -> Result<f64, String> {
        Ok(f64::from_le_bytes(
            self.take(8)?.try_into().expect("8 bytes"),
        ))
    }
}

/// Parses and checks serialized bytes into a snapshot for `instance`'s FMU.
pub fn deserialize<M: Model>(instance: &Instance<M>, bytes: &[u8]) -> Result<Snapshot<M>, String> {
    if bytes.len() < MAGIC.len() + 4 + 8 || &bytes[..MAGIC.len()] != MAGIC {
        return Err("not a seatvib FMU state (bad magic bytes or too short)".into());
    }
    let (body, tail) = bytes.split_at(bytes.len() - 8);
    let mut r = Reader {
        bytes: body,
        at: MAGIC.len(),
    };
    let version = r.u32()?;
    if version != FORMAT_VERSION {
        return Err(format!(
            "FMU state format version {version}; this FMU reads version {FORMAT_VERSION}"
        ));
    }
    let checksum = u64::from_le_bytes(tail.try_into().expect("8 bytes"));
    if fnv1a64(FNV_OFFSET, body) != checksum {
        return Err("checksum mismatch: the bytes are corrupt or truncated".into());
    }
    let guid_hash = r.u64()?;
    if guid_hash != instance.table.guid_hash {
        return Err(format!(
            "the state belongs to another FMU (not GUID {})",
            instance.table.guid
        ));
    }
    let interface_code = r.u32()?;
    let interface = Interface::from_code(interface_code)
        .ok_or_else(|| format!("invalid interface code {interface_code}"))?;
    if interface != instance.interface {
        return Err(format!(
            "the state was saved by a {} instance, this one is {}",
            interface.name(),
            instance.interface.name()
        ));
    }
    let state_code = r.u32()?;
    let state = State::from_code(state_code)
        .filter(|s| s.belongs_to(interface))
        .ok_or_else(|| format!("invalid state code {state_code} for {}", interface.name()))?;
    let time = r.f64()?;
    let start_time = r.f64()?;
    let has_stop = r.u8()?;
    let stop = r.f64()?;
    let n = r.u32()? as usize;
    if n != instance.table.vars.len() {
        return Err(format!(
            "the state holds {n} variables, this FMU has {}",
            instance.table.vars.len()
        ));
    }
    let mut values = Vec::with_capacity(n);
    for _ in 0..n {
        values.push(r.f64()?);
    }
    let has_model = r.u8()?;
    let n_model = r.u32()? as usize;
    let model_bytes = r.take(n_model)?;
    if r.at != body.len() {
        return Err(format!("{} unexpected trailing bytes", body.len() - r.at));
    }
    if !time.is_finite() || !start_time.is_finite() || has_stop > 1 || has_model > 1 {
        return Err("invalid header fields".into());
    }
    let model = if has_model == 1 {
        Some(instance.rebuild_model(&values, model_bytes)?)
    } else {
        None
    };
    Ok(Snapshot {
        guid_hash,
        interface,
        state,
        time,
        start_time,
        stop_time: (has_stop == 1).then_some(stop),
        values,
        model_stale: model.is_none(),
        model,
    })
}
