//! The host's side: serve the instances of one [`ComponentSource`] over an endpoint, one
//! request at a time, blocking on the request event between requests (no busy waiting).

use crate::endpoint::{Domain, Endpoint, Open, ServerPorts, Services};
use crate::protocol::*;
use iceoryx2::port::listener::ListenerWaitError;
use iceoryx2::prelude::SignalHandlingMode;
use spine_api::{Component, ComponentSource, Fmi2Error, Fmi2Result, InstantiateArgs, Status};
use std::time::Duration;

/// How a host serves.
#[derive(Debug, Clone)]
pub struct ServeSettings {
    pub domain: Domain,
    /// Serve one master (its instances one after the other) and exit when it says so
    /// ([`Call::Exit`]) or disconnects (a spawned host); otherwise serve masters one after
    /// the other until terminated (a host started by hand).
    pub once: bool,
    /// Exit when this process is no longer the parent (the master that spawned us died).
    pub parent: Option<u32>,
    /// How often the host looks up whether its master is still there while idle.
    pub idle_check: Duration,
}

impl Default for ServeSettings {
    fn default() -> Self {
        Self {
            domain: Domain::default(),
            once: false,
            parent: None,
            idle_check: Duration::from_millis(100),
        }
    }
}

/// What one request left to send back.
struct Reply {
    header: ReplyHeader,
    words: Vec<u64>,
}

/// One served component: at most one instance at a time.
struct Host<'a> {
    source: &'a dyn ComponentSource,
    instance: Option<Box<dyn Component>>,
    // scratch buffers reused per request
    vrs: Vec<u32>,
    reals: Vec<f64>,
    ints: Vec<i32>,
    bools: Vec<bool>,
    reply: Reply,
}

/// Serves `source` at `endpoint` until told to stop (see [`ServeSettings::once`]).
pub fn serve(
    source: &dyn ComponentSource,
    endpoint: &Endpoint,
    settings: &ServeSettings,
) -> Result<(), String> {
    let node = settings
        .domain
        .node("spine-host", SignalHandlingMode::HandleTerminationRequests)?;
    let services = endpoint.open(&node, Open::OrCreate)?;
    let ports = services.server_ports()?;
    // Ready: the master waits for this before its first request.
    ports
        .notifier
        .notify()
        .map_err(|e| format!("announcing readiness: {e:?}"))?;
    let mut host = Host {
        source,
        instance: None,
        vrs: Vec::new(),
        reals: Vec::new(),
        ints: Vec::new(),
        bools: Vec::new(),
        reply: Reply {
            header: ReplyHeader::default(),
            words: Vec::new(),
        },
    };
    let mut had_client = false;
    loop {
        let woken = match ports.listener.timed_wait(|_| {}, settings.idle_check) {
            Ok(n) => n,
            // SIGINT/SIGTERM while waiting: stop serving, leaving nothing behind.
            Err(ListenerWaitError::InterruptSignal) => return Ok(()),
            Err(e) => return Err(format!("waiting for requests: {e:?}")),
        };
        if handle_all(&mut host, &ports)? && settings.once {
            return Ok(());
        }
        // SIGINT/SIGTERM: stop serving, leaving nothing behind.
        if node.wait(Duration::ZERO).is_err() {
            return Ok(());
        }
        if woken == 0 {
            if !alive(&services, settings, &mut had_client, &node) {
                return Ok(());
            }
        } else {
            had_client = true;
        }
    }
}

/// Whether to go on serving: a once-host stops when its parent or its master is gone.
fn alive(
    services: &Services,
    settings: &ServeSettings,
    had_client: &mut bool,
    node: &iceoryx2::node::Node<iceoryx2::prelude::ipc_threadsafe::Service>,
) -> bool {
    if !settings.once {
        return true;
    }
    if let Some(p) = settings.parent {
        if std::os::unix::process::parent_id() != p {
            return false;
        }
    }
    // A master killed without a goodbye leaves its client port behind until someone cleans
    // up its node.
    node.try_cleanup_dead_nodes();
    let clients = services.clients();
    if clients > 0 {
        *had_client = true;
    }
    !(*had_client && clients == 0)
}

/// Answers every waiting request; true once the master said [`Call::Exit`].
fn handle_all(host: &mut Host, ports: &ServerPorts) -> Result<bool, String> {
    let mut exit = false;
    while let Some(request) = ports
        .server
        .receive()
        .map_err(|e| format!("receiving a request: {e:?}"))?
    {
        let header = *request.user_header();
        exit |= header.call == Call::Exit as u32;
        host.handle(&header, request.payload());
        let reply = &host.reply;
        let response = request
            .loan_slice_uninit(reply.words.len())
            .map_err(|e| format!("loaning a response: {e:?}"))?;
        let mut response = response;
        *response.user_header_mut() = reply.header;
        let response = response.write_from_slice(&reply.words);
        // A master that went away meanwhile cannot be answered; that is not our failure.
        let _ = response.send();
        drop(request);
        let _ = ports.notifier.notify();
    }
    Ok(exit)
}

impl Host<'_> {
    fn instance(&mut self) -> Fmi2Result<&mut Box<dyn Component>> {
        self.instance
            .as_mut()
            .ok_or_else(|| Fmi2Error::error("the host has no instance (fmi2Instantiate first)"))
    }

    fn handle(&mut self, h: &CallHeader, words: &[u64]) {
        self.reply.words.clear();
        self.reply.header = ReplyHeader::default();
        let outcome = self.execute(h, words);
        match outcome {
            Ok(status) => self.reply.header.status = status as i32,
            Err(e) => {
                self.reply.words.clear();
                let bytes = e.message.as_bytes();
                self.reply.header = ReplyHeader {
                    status: e.status as i32,
                    bytes: bytes.len() as u32,
                    ..ReplyHeader::default()
                };
                self.reply.words.resize(byte_words(bytes.len()), 0);
                pack_bytes(bytes, &mut self.reply.words);
            }
        }
    }

    /// Sets, the call, gets, in that order; reply words are left in `self.reply`.
    fn execute(&mut self, h: &CallHeader, words: &[u64]) -> Fmi2Result<Status> {
        let call = Call::from_code(h.call)
            .ok_or_else(|| Fmi2Error::fatal(format!("unknown call code {}", h.call)))?;
        let counts = |a: [u32; 3]| a.iter().map(|&n| n as usize).sum::<usize>();
        let needed =
            2 * counts(h.set) + counts(h.get) + h.items as usize + byte_words(h.bytes as usize);
        if words.len() < needed {
            return Err(Fmi2Error::fatal(format!(
                "malformed request: {} words, {needed} announced",
                words.len()
            )));
        }
        let mut at = 0;
        for (b, &n) in h.set.iter().enumerate() {
            let n = n as usize;
            if n == 0 {
                continue;
            }
            self.take_vrs(&words[at..at + n]);
            let values = &words[at + n..at + 2 * n];
            at += 2 * n;
            let c = self.instance.as_deref_mut().ok_or_else(|| {
                Fmi2Error::error("the host has no instance (fmi2Instantiate first)")
            })?;
            let r = match b {
                0 => {
                    self.reals.clear();
                    self.reals.extend(values.iter().map(|&w| f64::from_bits(w)));
                    c.set_real(&self.vrs, &self.reals)
                }
                1 => {
                    self.ints.clear();
                    self.ints.extend(values.iter().map(|&w| word_int(w)));
                    c.set_integer(&self.vrs, &self.ints)
                }
                _ => {
                    self.bools.clear();
                    self.bools.extend(values.iter().map(|&w| w != 0));
                    c.set_boolean(&self.vrs, &self.bools)
                }
            };
            r.map_err(|e| Fmi2Error {
                status: e.status,
                message: format!(
                    "{} (sent with {}): {}",
                    ["fmi2SetReal", "fmi2SetInteger", "fmi2SetBoolean"][b],
                    call.fmi_name(),
                    e.message
                ),
            })?;
        }
        let gets_at = at;
        at += counts(h.get);
        let items = &words[at..at + h.items as usize];
        at += h.items as usize;
        let bytes = unpack_bytes(&words[at..], h.bytes as usize);

        let status = self.call(call, h, items, &bytes)?;

        // Gets: values follow any bytes the call put in the reply (none for calls with gets).
        let mut at = gets_at;
        let mut got = [0u32; 3];
        let mut failed = false;
        let start = self.reply.words.len();
        for (b, &n) in h.get.iter().enumerate() {
            let n = n as usize;
            if n == 0 {
                continue;
            }
            self.take_vrs(&words[at..at + n]);
            at += n;
            let r = self.get(b, n);
            match r {
                Ok(()) => got[b] = n as u32,
                Err(e) if h.flags & FLAG_PREFETCH != 0 => {
                    let _ = e;
                    failed = true;
                    break;
                }
                Err(e) => return Err(e),
            }
        }
        if failed {
            self.reply.words.truncate(start);
            got = [0; 3];
        }
        self.reply.header.values_valid = (!failed) as u32;
        self.reply.header.get = got;
        Ok(status)
    }

    fn take_vrs(&mut self, words: &[u64]) {
        self.vrs.clear();
        self.vrs.extend(words.iter().map(|&w| w as u32));
    }

    /// `fmi2Get…` of base type `b` for `self.vrs`, appending the values to the reply.
    fn get(&mut self, b: usize, n: usize) -> Fmi2Result {
        let c = self
            .instance
            .as_deref_mut()
            .ok_or_else(|| Fmi2Error::error("the host has no instance (fmi2Instantiate first)"))?;
        let out = &mut self.reply.words;
        match b {
            0 => {
                self.reals.resize(n, 0.0);
                c.get_real(&self.vrs, &mut self.reals)?;
                out.extend(self.reals.iter().map(|x| x.to_bits()));
            }
            1 => {
                self.ints.resize(n, 0);
                c.get_integer(&self.vrs, &mut self.ints)?;
                out.extend(self.ints.iter().map(|&x| int_word(x)));
            }
            _ => {
                self.bools.resize(n, false);
                c.get_boolean(&self.vrs, &mut self.bools)?;
                out.extend(self.bools.iter().map(|&x| x as u64));
            }
        }
        Ok(())
    }

    /// Puts `bytes` into the reply's byte section.
    fn reply_bytes(&mut self, bytes: &[u8]) {
        let start = self.reply.words.len();
        self.reply.words.resize(start + byte_words(bytes.len()), 0);
        pack_bytes(bytes, &mut self.reply.words[start..]);
        self.reply.header.bytes = bytes.len() as u32;
    }

    fn call(
        &mut self,
        call: Call,
        h: &CallHeader,
        items: &[u64],
        bytes: &[u8],
    ) -> Fmi2Result<Status> {
        match call {
            Call::Describe => {
                let xml = self.source.model_description().to_xml();
                self.reply_bytes(xml.as_bytes());
            }
            Call::Instantiate => {
                let text = String::from_utf8_lossy(bytes);
                let mut parts = text.split('\0');
                let name = parts.next().unwrap_or("");
                let mut args = InstantiateArgs::new(name);
                if let Some(dir) = parts.next().filter(|d| !d.is_empty()) {
                    args = args.with_resources(dir);
                }
                args.logging_on = h.flags & FLAG_LOGGING != 0;
                self.instance = Some(self.source.instantiate(&args)?);
            }
            Call::SetupExperiment => {
                let tol = (h.flags & FLAG_TOLERANCE != 0).then_some(h.tolerance);
                let stop = (h.flags & FLAG_STOP != 0).then_some(h.stop);
                self.instance()?.setup_experiment(tol, h.time, stop)?;
            }
            Call::EnterInitializationMode => self.instance()?.enter_initialization_mode()?,
            Call::ExitInitializationMode => self.instance()?.exit_initialization_mode()?,
            Call::DoStep => {
                let no_prior = h.flags & FLAG_NO_SET_PRIOR != 0;
                return self.instance()?.do_step(h.time, h.step, no_prior);
            }
            Call::Exchange => {}
            Call::GetState => {
                let state = self.instance()?.get_fmu_state()?;
                self.reply_bytes(&state);
            }
            Call::SetState => self.instance()?.set_fmu_state(bytes)?,
            Call::SetString => {
                let vrs: Vec<u32> = items.iter().map(|&w| w as u32).collect();
                let text = String::from_utf8_lossy(bytes);
                let values: Vec<String> = text.split_terminator('\0').map(str::to_string).collect();
                if values.len() != vrs.len() {
                    return Err(Fmi2Error::fatal(format!(
                        "malformed fmi2SetString: {} references, {} strings",
                        vrs.len(),
                        values.len()
                    )));
                }
                self.instance()?.set_string(&vrs, &values)?;
            }
            Call::GetString => {
                let vrs: Vec<u32> = items.iter().map(|&w| w as u32).collect();
                let values = self.instance()?.get_string(&vrs)?;
                let mut joined = Vec::new();
                for v in values {
                    joined.extend_from_slice(v.as_bytes());
                    joined.push(0);
                }
                self.reply_bytes(&joined);
            }
            Call::Terminate => self.instance()?.terminate()?,
            Call::Reset => self.instance()?.reset()?,
            Call::Free => self.instance = None,
            // a host started by hand serves the next master; `serve` ends a spawned one
            Call::Exit => self.instance = None,
        }
        Ok(Status::Ok)
    }
}
