//! The wire format between the master's proxy and a host: one request and one response per
//! component call, each a fixed-layout header (`#[repr(C)]`, [`ZeroCopySend`]) followed by a
//! slice of 64-bit words. No serialization on the hot path: value references and values are
//! written straight into the shared-memory slice and read straight out of it.
//!
//! Words carry Real values bit for bit (`f64::to_bits`), so a value crosses the boundary
//! unchanged; value references, Integers and Booleans are widened to 64 bits; byte strings
//! (instance name, FMU state, model description, error messages) are packed eight bytes per
//! word, little-endian.
//!
//! Request words: for Real, Integer, Boolean in turn, the value references set and then their
//! values ([`CallHeader::set`] counts); then for each base type the value references to get
//! ([`CallHeader::get`]); then [`CallHeader::items`] value references of a String call; then
//! [`CallHeader::bytes`] bytes. Response words: [`ReplyHeader::bytes`] bytes, then the values
//! got, in the order asked.

use iceoryx2::prelude::ZeroCopySend;
use spine_api::Status;

/// Which component call a request carries (FMI 2.0 names in the docs of each).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[repr(u32)]
pub enum Call {
    /// The host's model description XML (bytes in the reply); no instance needed.
    Describe = 1,
    /// `fmi2Instantiate`: bytes = instance name, NUL, resource folder (may be empty).
    Instantiate = 2,
    /// `fmi2SetupExperiment`: `time` = start time, `tolerance`, `stop` per the flags.
    SetupExperiment = 3,
    /// `fmi2EnterInitializationMode`
    EnterInitializationMode = 4,
    /// `fmi2ExitInitializationMode`
    ExitInitializationMode = 5,
    /// `fmi2DoStep` from `time` by `step`.
    DoStep = 6,
    /// Only the sets and gets of the request (`fmi2Set…`/`fmi2Get…`).
    Exchange = 7,
    /// `fmi2GetFMUstate` + serialize: the state bytes come back in the reply.
    GetState = 8,
    /// deserialize + `fmi2SetFMUstate`: the state bytes travel in the request.
    SetState = 9,
    /// `fmi2SetString`: value references as words (`items`), the strings as bytes, each
    /// followed by a NUL.
    SetString = 10,
    /// `fmi2GetString`: value references as words (`items`); NUL-terminated strings back.
    GetString = 11,
    /// `fmi2Terminate`
    Terminate = 12,
    /// `fmi2Reset`
    Reset = 13,
    /// `fmi2FreeInstance`: the host drops the instance (a spawned host then waits for the
    /// next `fmi2Instantiate` of its master, or [`Call::Exit`]).
    Free = 14,
    /// Not FMI: the master needs this spawned host no more; it answers, then exits.
    Exit = 15,
}

impl Call {
    pub fn from_code(code: u32) -> Option<Call> {
        use Call::*;
        Some(match code {
            1 => Describe,
            2 => Instantiate,
            3 => SetupExperiment,
            4 => EnterInitializationMode,
            5 => ExitInitializationMode,
            6 => DoStep,
            7 => Exchange,
            8 => GetState,
            9 => SetState,
            10 => SetString,
            11 => GetString,
            12 => Terminate,
            13 => Reset,
            14 => Free,
            15 => Exit,
            _ => return None,
        })
    }

    /// The FMI function the call stands for, for messages.
    pub fn fmi_name(self) -> &'static str {
        use Call::*;
        match self {
            Describe => "describe",
            Instantiate => "fmi2Instantiate",
            SetupExperiment => "fmi2SetupExperiment",
            EnterInitializationMode => "fmi2EnterInitializationMode",
            ExitInitializationMode => "fmi2ExitInitializationMode",
            DoStep => "fmi2DoStep",
            Exchange => "fmi2Get/fmi2Set",
            GetState => "fmi2GetFMUstate",
            SetState => "fmi2SetFMUstate",
            SetString => "fmi2SetString",
            GetString => "fmi2GetString",
            Terminate => "fmi2Terminate",
            Reset => "fmi2Reset",
            Free => "fmi2FreeInstance",
            Exit => "exit",
        }
    }
}

/// `fmi2DoStep`'s `noSetFMUStatePriorToCurrentPoint`.
pub const FLAG_NO_SET_PRIOR: u32 = 1;
/// `fmi2SetupExperiment` with a tolerance.
pub const FLAG_TOLERANCE: u32 = 2;
/// `fmi2SetupExperiment` with a stop time.
pub const FLAG_STOP: u32 = 4;
/// `fmi2Instantiate` with logging on.
pub const FLAG_LOGGING: u32 = 8;
/// The gets of this request are a prefetch: if one fails, the call still succeeds and the
/// reply says the values are not there ([`ReplyHeader::values_valid`] = 0).
pub const FLAG_PREFETCH: u32 = 16;

/// The request header.
#[derive(Debug, Clone, Copy, Default, ZeroCopySend)]
#[repr(C)]
#[type_name("SpineCallHeader")]
pub struct CallHeader {
    /// [`Call`] as its code.
    pub call: u32,
    /// `FLAG_…` bits.
    pub flags: u32,
    /// s: the communication point of `fmi2DoStep`, the start time of `fmi2SetupExperiment`.
    pub time: f64,
    /// s: the communication step size of `fmi2DoStep`.
    pub step: f64,
    /// `fmi2SetupExperiment`'s relative tolerance (with [`FLAG_TOLERANCE`]).
    pub tolerance: f64,
    /// s: `fmi2SetupExperiment`'s stop time (with [`FLAG_STOP`]).
    pub stop: f64,
    /// Number of Real, Integer, Boolean variables set before the call.
    pub set: [u32; 3],
    /// Number of Real, Integer, Boolean variables got after the call.
    pub get: [u32; 3],
    /// Value references of `fmi2SetString`/`fmi2GetString`.
    pub items: u32,
    /// Length of the byte section.
    pub bytes: u32,
}

/// The response header.
#[derive(Debug, Clone, Copy, Default, ZeroCopySend)]
#[repr(C)]
#[type_name("SpineReplyHeader")]
pub struct ReplyHeader {
    /// `fmi2Status` of the call (numeric, as in the standard); on failure the bytes are
    /// the message.
    pub status: i32,
    /// 1 when the values got follow; 0 when a prefetch failed (no value words then).
    pub values_valid: u32,
    /// Number of Real, Integer, Boolean values got.
    pub get: [u32; 3],
    /// Length of the byte section.
    pub bytes: u32,
}

/// `fmi2Status` from its number.
pub fn status_from_code(code: i32) -> Status {
    match code {
        0 => Status::Ok,
        1 => Status::Warning,
        2 => Status::Discard,
        3 => Status::Error,
        5 => Status::Pending,
        _ => Status::Fatal,
    }
}

/// Words needed for `n` bytes.
pub fn byte_words(n: usize) -> usize {
    n.div_ceil(8)
}

/// Packs `bytes` into `out` (eight per word, little-endian, zero padded).
pub fn pack_bytes(bytes: &[u8], out: &mut [u64]) {
    for (w, chunk) in out.iter_mut().zip(bytes.chunks(8)) {
        let mut b = [0u8; 8];
        b[..chunk.len()].copy_from_slice(chunk);
        *w = u64::from_le_bytes(b);
    }
}

/// Unpacks `n` bytes from `words`.
pub fn unpack_bytes(words: &[u64], n: usize) -> Vec<u8> {
    let mut out = Vec::with_capacity(n);
    for w in words {
        out.extend_from_slice(&w.to_le_bytes());
    }
    out.truncate(n);
    out
}

/// An Integer as a word.
pub fn int_word(x: i32) -> u64 {
    x as i64 as u64
}

/// A word as an Integer (the inverse of [`int_word`]).
pub fn word_int(w: u64) -> i32 {
    w as i64 as i32
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bytes_and_numbers_round_trip_bit_for_bit() {
        for n in [0usize, 1, 7, 8, 9, 23] {
            let bytes: Vec<u8> = (0..n as u8).map(|i| i.wrapping_mul(37)).collect();
            let mut words = vec![0; byte_words(n)];
            pack_bytes(&bytes, &mut words);
            assert_eq!(unpack_bytes(&words, n), bytes);
        }
        for x in [i32::MIN, -1, 0, 1, i32::MAX] {
            assert_eq!(word_int(int_word(x)), x);
        }
        for x in [f64::MIN_POSITIVE, -0.0, 0.1, f64::MAX, f64::NAN, 5e-324] {
            assert_eq!(f64::from_bits(x.to_bits()).to_bits(), x.to_bits());
        }
        for c in 1..=15 {
            assert_eq!(Call::from_code(c).map(|k| k as u32), Some(c));
        }
        assert_eq!(Call::from_code(0), None);
        for s in [Status::Ok, Status::Warning, Status::Discard, Status::Error] {
            assert_eq!(status_from_code(s as i32), s);
        }
    }
}
