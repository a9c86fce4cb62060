//! FMU states: the deep copy behind `fmi2GetFMUstate`/`fmi2SetFMUstate`, and its
//! versioned byte format behind `fmi2SerializeFMUstate`/`fmi2DeSerializeFMUstate`:
//! magic, version, model identifier, GUID, a CBOR payload of [`Snapshot`] and a CRC-32,
//! each checked on reading with the first failure named. CBOR keeps every `f64`'s bits,
//! so a deserialized state continues bit for bit. The byte layout: `docs/FMI.md`,
//! section "FMU states and their serialized format".

use serde::{Deserialize, Serialize};

use crate::model::Fmi2Model;
use crate::state::MachineState;

/// The layer's own part of an FMU state.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct LayerState {
    pub machine: MachineState,
    /// The current communication point, s.
    pub time: f64,
    pub start_time: f64,
    pub stop_time: Option<f64>,
    pub tolerance: Option<f64>,
    /// What `fmi2GetRealStatus(fmi2LastSuccessfulTime)` answers, s.
    pub last_successful_time: f64,
    /// The `fmi2Status` the last `fmi2DoStep` returned.
    pub last_step_status: u32,
}

impl LayerState {
    /// The state right after `fmi2Instantiate` (and `fmi2Reset`).
    pub fn instantiated() -> Self {
        Self {
            machine: MachineState::INSTANTIATED,
            time: 0.0,
            start_time: 0.0,
            stop_time: None,
            tolerance: None,
            last_successful_time: 0.0,
            last_step_status: crate::ffi::fmi2OK,
        }
    }
}

/// Everything an FMU state holds: the layer state and a deep copy of the model.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(bound = "M: Fmi2Model")]
pub struct Snapshot<M> {
    pub layer: LayerState,
    pub model: M,
}

/// Tag of a live `fmi2FMUstate`, so that a pointer to something else is refused.
const STATE_MAGIC: u64 = 0x4346_4d55_5354_4154; // "CFMUSTAT"
const DEAD_MAGIC: u64 = 0;

/// What an `fmi2FMUstate` points to. `repr(C)` keeps the two tags at the front, so
/// that they can be read whatever model the pointer belongs to.
#[repr(C)]
pub struct FmuState<M> {
    magic: u64,
    /// Hash of the model identifier of the FMU that made it.
    owner: u64,
    pub snapshot: Snapshot<M>,
}

impl<M> FmuState<M> {
    pub fn new(snapshot: Snapshot<M>, owner: u64) -> Self {
        Self {
            magic: STATE_MAGIC,
            owner,
            snapshot,
        }
    }

    /// Whether this looks like a live FMU state of the FMU with this owner tag (best
    /// effort: it catches a component, a freed state or another FMU's state handed in
    /// by mistake, not arbitrary garbage).
    pub fn is_live_for(&self, owner: u64) -> bool {
        self.magic == STATE_MAGIC && self.owner == owner
    }
}

impl<M> Drop for FmuState<M> {
    fn drop(&mut self) {
        self.magic = DEAD_MAGIC;
    }
}

const MAGIC: &[u8; 8] = b"CFMUSTAT";
/// The version this build writes and the only one it reads.
pub const FORMAT_VERSION: u32 = 1;

/// Why a byte blob was not accepted as a serialized FMU state.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum FormatError {
    #[error("not a serialized FMU state of castfmu (magic bytes missing)")]
    NotAnFmuState,
    #[error("truncated: {needed} bytes needed, {got} given")]
    Truncated { needed: usize, got: usize },
    #[error("{extra} bytes after the end of the serialized state")]
    TrailingBytes { extra: usize },
    #[error("format version {found}, this FMU reads version {FORMAT_VERSION}")]
    Version { found: u32 },
    #[error("corrupted: checksum {stored:#010x} stored, {computed:#010x} computed")]
    Corrupted { stored: u32, computed: u32 },
    #[error(
        "foreign: serialized by model `{identifier}` GUID {guid}, this is model `{expected_identifier}` GUID {expected_guid}"
    )]
    Foreign {
        identifier: String,
        guid: String,
        expected_identifier: String,
        expected_guid: String,
    },
    #[error("the payload does not decode: {0}")]
    Payload(String),
    #[error("cannot encode the FMU state: {0}")]
    Encode(String),
}

/// The identity a serialized state is bound to.
#[derive(Debug, Clone, Copy)]
pub struct Identity<'a> {
    pub model_identifier: &'a str,
    pub guid: &'a str,
}

fn put_str(out: &mut Vec<u8>, s: &str) -> Result<(), FormatError> {
    let n = u16::try_from(s.len()).map_err(|_| FormatError::Encode(format!("`{s}` too long")))?;
    out.extend_from_slice(&n.to_le_bytes());
    out.extend_from_slice(s.as_bytes());
    Ok(())
}

/// Writes `snapshot` in format version 1.
pub fn serialize<M: Fmi2Model>(
    snapshot: &Snapshot<M>,
    id: Identity<'_>,
) -> Result<Vec<u8>, FormatError> {
    let mut payload = Vec::new();
    ciborium::into_writer(snapshot, &mut payload)
        .map_err(|e| FormatError::Encode(e.to_string()))?;
    let mut out = Vec::with_capacity(payload.len() + 64);
    out.extend_from_slice(MAGIC);
    out.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
    put_str(&mut out, id.model_identifier)?;
    put_str(&mut out, id.guid)?;
    out.extend_from_slice(&(payload.len() as u64).to_le_bytes());
    out.extend_from_slice(&payload);
    let crc = crc32fast::hash(&out);
    out.extend_from_slice(&crc.to_le_bytes());
    Ok(out)
}

/// A forward reader over the blob that reports truncation.
struct Reader<'a> {
    bytes: &'a [u8],
    pos: usize,
}

impl<'a> Reader<'a> {
    fn take(&mut self, n: usize) -> Result<&'a [u8], FormatError> {
        let end = self.pos.checked_add(n).ok_or(FormatError::Truncated {
            needed: usize::MAX,
            got: self.bytes.len(),
        })?;
        let slice = self
            .bytes
            .get(self.pos..end)
            .ok_or(FormatError::Truncated {
                needed: end,
                got: self.bytes.len(),
            })?;
        self.pos = end;
        Ok(slice)
    }

    fn array<const N: usize>(&mut self) -> Result<[u8; N], FormatError> {
        let mut a = [0; N];
        a.copy_from_slice(self.take(N)?);
        Ok(a)
    }

    fn string(&mut self) -> Result<String, FormatError> {
        let n = u16::from_le_bytes(self.array()?) as usize;
        Ok(String::from_utf8_lossy(self.take(n)?).into_owned())
    }
}

/// Reads a blob written by [`serialize`], refusing anything else (see module docs).
pub fn deserialize<M: Fmi2Model>(
    bytes: &[u8],
    id: Identity<'_>,
) -> Result<Snapshot<M>, FormatError> {
    let mut r = Reader { bytes, pos: 0 };
    if bytes.len() < MAGIC.len() {
        return if MAGIC.starts_with(bytes) {
            Err(FormatError::Truncated {
                needed: MAGIC.len(),
                got: bytes.len(),
            })
        } else {
            Err(FormatError::NotAnFmuState)
        };
    }
    if r.take(MAGIC.len())? != MAGIC {
        return Err(FormatError::NotAnFmuState);
    }
    let version = u32::from_le_bytes(r.array()?);
    if version != FORMAT_VERSION {
        return Err(FormatError::Version { found: version });
    }
    let identifier = r.string()?;
    let guid = r.string()?;
    let len = u64::from_le_bytes(r.array()?);
    let len = usize::try_from(len).map_err(|_| FormatError::Truncated {
        needed: usize::MAX,
        got: bytes.len(),
    })?;
    let payload = r.take(len)?;
    let body_end = r.pos;
    let stored = u32::from_le_bytes(r.array()?);
    if r.pos != bytes.len() {
        return Err(FormatError::TrailingBytes {
            extra: bytes.len() - r.pos,
        });
    }
    let computed = crc32fast::hash(&bytes[..body_end]);
    if stored != computed {
        return Err(FormatError::Corrupted { stored, computed });
    }
    if identifier != id.model_identifier || guid != id.guid {
        return Err(FormatError::Foreign {
            identifier,
            guid,
            expected_identifier: id.model_identifier.to_string(),
            expected_guid: id.guid.to_string(),
        });
    }
    ciborium::from_reader(payload).map_err(|e| FormatError::Payload(e.to_string()))
}
