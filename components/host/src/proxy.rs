//! [`RemoteComponent`]: a [`Component`] whose instance lives in a host process. The master
//! cannot tell it from an in-process one; every call has the same effect in the same order.
//!
//! One round trip per step: `fmi2Set…` calls are kept until the next call that needs the
//! host and travel with it (their errors come back from that call, naming the set). After a
//! call, the values the master read after the previous such call (the same value reference
//! lists, learned as it asks) come back with the reply, so the `fmi2Get…` calls that follow
//! are answered locally. Any other get is a round trip of its own, and is learned.

use crate::pool::Lease;
use crate::protocol::*;
use spine_api::{Component, Fmi2Error, Fmi2Result, ModelDescription, Status};

/// A list of value references the master reads as a whole, and where its values sit.
#[derive(Debug, Clone)]
struct GetList {
    base: usize,
    vrs: Vec<u32>,
    offset: usize,
}

/// Most lists learned (the master reads two per step: outputs and records).
const MAX_LISTS: usize = 16;

const REAL: usize = 0;
const INTEGER: usize = 1;
const BOOLEAN: usize = 2;

/// A component instance in another process.
pub struct RemoteComponent {
    description: ModelDescription,
    conn: Lease,
    /// Pending sets per base type: value references and values as words.
    set_vrs: [Vec<u32>; 3],
    set_words: [Vec<u64>; 3],
    lists: Vec<GetList>,
    /// The learned lists' value references per base type, concatenated.
    prefetch: [Vec<u32>; 3],
    /// Values of `prefetch` after the last call, when `cached`.
    cache: [Vec<u64>; 3],
    cached: bool,
    words: Vec<u64>,
    /// After a transport failure, every call returns it.
    broken: Option<Fmi2Error>,
    freed: bool,
}

/// What a request gets after its call.
enum Gets<'a> {
    None,
    /// The learned lists, as a prefetch.
    Learned,
    /// These references of one base type.
    These(usize, &'a [u32]),
}

impl RemoteComponent {
    /// Wraps a connection whose host already instantiated the component.
    pub fn new(description: ModelDescription, conn: Lease) -> Self {
        Self {
            description,
            conn,
            set_vrs: Default::default(),
            set_words: Default::default(),
            lists: Vec::new(),
            prefetch: Default::default(),
            cache: Default::default(),
            cached: false,
            words: Vec::new(),
            broken: None,
            freed: false,
        }
    }

    /// Request/response round trips made so far.
    pub fn round_trips(&self) -> u64 {
        self.conn.round_trips
    }

    /// Who serves this instance, for messages.
    pub fn peer(&self) -> String {
        self.conn.describe_peer()
    }

    /// One round trip: pending sets, `call`, then `gets`. Returns the call's status; the
    /// reply's bytes and values stay in the connection.
    fn request(
        &mut self,
        mut header: CallHeader,
        gets: Gets,
        items: &[u32],
        bytes: &[u8],
    ) -> Fmi2Result<(Status, ReplyHeader)> {
        if let Some(e) = &self.broken {
            return Err(e.clone());
        }
        let w = &mut self.words;
        w.clear();
        for b in 0..3 {
            header.set[b] = self.set_vrs[b].len() as u32;
            w.extend(self.set_vrs[b].iter().map(|&v| v as u64));
            w.extend_from_slice(&self.set_words[b]);
            self.set_vrs[b].clear();
            self.set_words[b].clear();
        }
        match gets {
            Gets::None => {}
            Gets::Learned => {
                header.flags |= FLAG_PREFETCH;
                for b in 0..3 {
                    header.get[b] = self.prefetch[b].len() as u32;
                    w.extend(self.prefetch[b].iter().map(|&v| v as u64));
                }
            }
            Gets::These(b, vrs) => {
                header.get[b] = vrs.len() as u32;
                w.extend(vrs.iter().map(|&v| v as u64));
            }
        }
        header.items = items.len() as u32;
        w.extend(items.iter().map(|&v| v as u64));
        header.bytes = bytes.len() as u32;
        let at = w.len();
        w.resize(at + byte_words(bytes.len()), 0);
        pack_bytes(bytes, &mut w[at..]);
        self.cached = false;

        let reply = match self.conn.call(&header, &self.words) {
            Ok(r) => r,
            Err(e) => {
                self.broken = Some(e.clone());
                return Err(e);
            }
        };
        let status = status_from_code(reply.status);
        if !status.is_success() {
            let n = reply.bytes as usize;
            let message = String::from_utf8_lossy(&unpack_bytes(&self.conn.reply, n)).into_owned();
            return Err(Fmi2Error { status, message });
        }
        if matches!(gets, Gets::Learned) && reply.values_valid == 1 {
            let mut at = byte_words(reply.bytes as usize);
            for b in 0..3 {
                let n = self.prefetch[b].len();
                self.cache[b].clear();
                self.cache[b].extend_from_slice(&self.conn.reply[at..at + n]);
                at += n;
            }
            self.cached = true;
        }
        Ok((status, reply))
    }

    /// A call of its own with the learned prefetch.
    fn simple(&mut self, call: Call) -> Fmi2Result<Status> {
        let header = CallHeader {
            call: call as u32,
            ..Default::default()
        };
        self.request(header, Gets::Learned, &[], &[])
            .map(|(s, _)| s)
    }

    /// The values of `vrs` (base type `b`) as words, in `out`.
    fn get_words(&mut self, b: usize, vrs: &[u32], out: &mut dyn FnMut(&[u64])) -> Fmi2Result {
        let pending = self.set_vrs.iter().any(|v| !v.is_empty());
        if self.cached && !pending {
            if let Some(l) = self.lists.iter().find(|l| l.base == b && l.vrs == vrs) {
                out(&self.cache[b][l.offset..l.offset + vrs.len()]);
                return Ok(());
            }
        }
        let header = CallHeader {
            call: Call::Exchange as u32,
            ..Default::default()
        };
        self.request(header, Gets::These(b, vrs), &[], &[])?;
        out(&self.conn.reply[..vrs.len()]);
        if self.lists.len() < MAX_LISTS && !self.lists.iter().any(|l| l.base == b && l.vrs == vrs) {
            self.lists.push(GetList {
                base: b,
                vrs: vrs.to_vec(),
                offset: self.prefetch[b].len(),
            });
            self.prefetch[b].extend_from_slice(vrs);
        }
        Ok(())
    }

    fn set_words(
        &mut self,
        b: usize,
        vrs: &[u32],
        n: usize,
        word: impl Fn(usize) -> u64,
    ) -> Fmi2Result {
        if vrs.len() != n {
            return Err(Fmi2Error::error(format!(
                "{} value references but {n} values",
                vrs.len()
            )));
        }
        self.set_vrs[b].extend_from_slice(vrs);
        self.set_words[b].extend((0..n).map(word));
        self.cached = false;
        Ok(())
    }

    /// `fmi2FreeInstance`: the host drops the instance (a spawned host goes back to its
    /// source's pool when this proxy is dropped).
    pub fn free(&mut self) {
        if self.freed {
            return;
        }
        self.freed = true;
        if self.broken.is_none() {
            let header = CallHeader {
                call: Call::Free as u32,
                ..Default::default()
            };
            if self.request(header, Gets::None, &[], &[]).is_ok() {
                self.conn.give_back();
            }
        }
    }
}

impl Drop for RemoteComponent {
    fn drop(&mut self) {
        self.free();
    }
}

impl Component for RemoteComponent {
    fn model_description(&self) -> &ModelDescription {
        &self.description
    }

    fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start_time: f64,
        stop_time: Option<f64>,
    ) -> Fmi2Result {
        let mut h = CallHeader {
            call: Call::SetupExperiment as u32,
            time: start_time,
            ..Default::default()
        };
        if let Some(t) = tolerance {
            h.flags |= FLAG_TOLERANCE;
            h.tolerance = t;
        }
        if let Some(s) = stop_time {
            h.flags |= FLAG_STOP;
            h.stop = s;
        }
        self.request(h, Gets::None, &[], &[]).map(|_| ())
    }

    fn enter_initialization_mode(&mut self) -> Fmi2Result {
        self.simple(Call::EnterInitializationMode).map(|_| ())
    }

    fn exit_initialization_mode(&mut self) -> Fmi2Result {
        self.simple(Call::ExitInitializationMode).map(|_| ())
    }

    fn do_step(
        &mut self,
        current_communication_point: f64,
        communication_step_size: f64,
        no_set_fmu_state_prior_to_current_point: bool,
    ) -> Fmi2Result<Status> {
        let h = CallHeader {
            call: Call::DoStep as u32,
            flags: if no_set_fmu_state_prior_to_current_point {
                FLAG_NO_SET_PRIOR
            } else {
                0
            },
            time: current_communication_point,
            step: communication_step_size,
            ..Default::default()
        };
        self.request(h, Gets::Learned, &[], &[]).map(|(s, _)| s)
    }

    fn get_real(&mut self, vr: &[u32], values: &mut [f64]) -> Fmi2Result {
        check_len(vr.len(), values.len())?;
        self.get_words(REAL, vr, &mut |w| {
            for (v, x) in values.iter_mut().zip(w) {
                *v = f64::from_bits(*x);
            }
        })
    }

    fn set_real(&mut self, vr: &[u32], values: &[f64]) -> Fmi2Result {
        self.set_words(REAL, vr, values.len(), |i| values[i].to_bits())
    }

    fn get_integer(&mut self, vr: &[u32], values: &mut [i32]) -> Fmi2Result {
        check_len(vr.len(), values.len())?;
        self.get_words(INTEGER, vr, &mut |w| {
            for (v, x) in values.iter_mut().zip(w) {
                *v = word_int(*x);
            }
        })
    }

    fn set_integer(&mut self, vr: &[u32], values: &[i32]) -> Fmi2Result {
        self.set_words(INTEGER, vr, values.len(), |i| int_word(values[i]))
    }

    fn get_boolean(&mut self, vr: &[u32], values: &mut [bool]) -> Fmi2Result {
        check_len(vr.len(), values.len())?;
        self.get_words(BOOLEAN, vr, &mut |w| {
            for (v, x) in values.iter_mut().zip(w) {
                *v = *x != 0;
            }
        })
    }

    fn set_boolean(&mut self, vr: &[u32], values: &[bool]) -> Fmi2Result {
        self.set_words(BOOLEAN, vr, values.len(), |i| values[i] as u64)
    }

    fn get_string(&mut self, vr: &[u32]) -> Fmi2Result<Vec<String>> {
        let h = CallHeader {
            call: Call::GetString as u32,
            ..Default::default()
        };
        let (_, reply) = self.request(h, Gets::None, vr, &[])?;
        let bytes = unpack_bytes(&self.conn.reply, reply.bytes as usize);
        Ok(String::from_utf8_lossy(&bytes)
            .split_terminator('\0')
            .map(str::to_string)
            .collect())
    }

    fn set_string(&mut self, vr: &[u32], values: &[String]) -> Fmi2Result {
        check_len(vr.len(), values.len())?;
        if values.iter().any(|s| s.contains('\0')) {
            return Err(Fmi2Error::error("fmi2SetString: a string contains NUL"));
        }
        let mut bytes = Vec::new();
        for s in values {
            bytes.extend_from_slice(s.as_bytes());
            bytes.push(0);
        }
        let h = CallHeader {
            call: Call::SetString as u32,
            ..Default::default()
        };
        self.request(h, Gets::None, vr, &bytes).map(|_| ())
    }

    fn get_fmu_state(&mut self) -> Fmi2Result<Vec<u8>> {
        let h = CallHeader {
            call: Call::GetState as u32,
            ..Default::default()
        };
        let (_, reply) = self.request(h, Gets::Learned, &[], &[])?;
        Ok(unpack_bytes(&self.conn.reply, reply.bytes as usize))
    }

    fn set_fmu_state(&mut self, state: &[u8]) -> Fmi2Result {
        let h = CallHeader {
            call: Call::SetState as u32,
            ..Default::default()
        };
        self.request(h, Gets::Learned, &[], state).map(|_| ())
    }

    fn terminate(&mut self) -> Fmi2Result {
        self.simple(Call::Terminate).map(|_| ())
    }

    fn reset(&mut self) -> Fmi2Result {
        self.simple(Call::Reset).map(|_| ())
    }
}

fn check_len(vrs: usize, values: usize) -> Fmi2Result {
    if vrs == values {
        Ok(())
    } else {
        Err(Fmi2Error::error(format!(
            "{vrs} value references but {values} values"
        )))
    }
}
