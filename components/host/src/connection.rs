//! The master's end of one host: spawning it (or attaching to one started by hand), the
//! start-up handshake, and one blocking request/response round trip per call, with a timeout
//! and a liveness check of the host while waiting.

use crate::endpoint::{ClientPorts, Domain, Endpoint, Open, Services};
use crate::protocol::{Call, CallHeader, ReplyHeader};
use iceoryx2::node::Node;
use iceoryx2::port::listener::ListenerWaitError;
use iceoryx2::prelude::{ipc_threadsafe, SignalHandlingMode};
use spine_api::Fmi2Error;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

/// How the master reaches and watches its hosts.
#[derive(Debug, Clone)]
pub struct ProcessSettings {
    pub domain: Domain,
    /// Longest wait for one reply, s (a step of a finite-element component may take a while).
    pub timeout: Duration,
    /// Longest wait for a spawned host to announce that it serves.
    pub startup_timeout: Duration,
    /// How often a wait looks whether the host still runs: a crashed host is noticed within
    /// about this time.
    pub liveness_check: Duration,
    /// Busy-poll for a reply this long before blocking (zero, the default: block at once).
    pub spin: Duration,
    /// The host program, run with the host's arguments; `None`: `spine host`, see
    /// [`locate_host`].
    pub program: Option<PathBuf>,
}

impl Default for ProcessSettings {
    fn default() -> Self {
        Self {
            domain: Domain::from_env(),
            timeout: Duration::from_secs(60),
            startup_timeout: Duration::from_secs(20),
            liveness_check: Duration::from_millis(50),
            spin: Duration::ZERO,
            program: None,
        }
    }
}

/// File name of the host program: `spine` itself, run as `spine host …`.
pub const HOST_PROGRAM: &str = "spine";
/// The subcommand that makes [`HOST_PROGRAM`] a host.
pub const HOST_SUBCOMMAND: &str = "host";
/// Environment variable that names the host program (run with the host's arguments, no
/// subcommand).
pub const HOST_ENV: &str = "SPINE_HOST";

/// How a host is started: a program and the arguments before the host's own (`--service`,
/// `--type`/`--fmu`, …).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct HostCommand {
    pub program: PathBuf,
    pub leading_args: Vec<String>,
}

impl std::fmt::Display for HostCommand {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}", self.program.display())?;
        for a in &self.leading_args {
            write!(f, " {a}")?;
        }
        Ok(())
    }
}

/// The host program: `explicit` if given, else `$SPINE_HOST` (each run with the host's
/// arguments), else `spine host` — this very executable when it is `spine`, otherwise
/// `spine` next to it or one folder up (cargo puts tests and examples one level below the
/// binaries).
pub fn locate_host(explicit: Option<&Path>) -> Result<HostCommand, String> {
    let bare = |program: PathBuf| HostCommand {
        program,
        leading_args: Vec::new(),
    };
    if let Some(p) = explicit {
        return if p.is_file() {
            Ok(bare(p.to_path_buf()))
        } else {
            Err(format!("the host program {} does not exist", p.display()))
        };
    }
    if let Some(p) = std::env::var_os(HOST_ENV) {
        let p = PathBuf::from(p);
        return if p.is_file() {
            Ok(bare(p))
        } else {
            Err(format!("{HOST_ENV}={} does not exist", p.display()))
        };
    }
    let exe = std::env::current_exe().map_err(|e| format!("cannot find this program: {e}"))?;
    let name = format!("{HOST_PROGRAM}{}", std::env::consts::EXE_SUFFIX);
    let spine = |program: PathBuf| HostCommand {
        program,
        leading_args: vec![HOST_SUBCOMMAND.to_string()],
    };
    if exe.file_name().is_some_and(|n| n == name.as_str()) {
        return Ok(spine(exe));
    }
    let mut looked = Vec::new();
    let mut dir = exe.parent();
    for _ in 0..2 {
        let Some(d) = dir else { break };
        let p = d.join(&name);
        if p.is_file() {
            return Ok(spine(p));
        }
        looked.push(d.display().to_string());
        dir = d.parent();
    }
    Err(format!(
        "the host program {HOST_PROGRAM} is not installed next to {} (looked in {}); build it \
         with `cargo build --release -p spine-master --bin {HOST_PROGRAM}` or set {HOST_ENV}",
        exe.display(),
        looked.join(", ")
    ))
}

/// Who answers.
enum Peer {
    /// A host this master spawned.
    Child(Child),
    /// A host started by hand.
    Attached,
}

/// One connected host.
pub struct Connection {
    node: Node<ipc_threadsafe::Service>,
    services: Services,
    ports: ClientPorts,
    peer: Peer,
    settings: ProcessSettings,
    endpoint: Endpoint,
    /// The host announced that it serves.
    ready: bool,
    /// The last reply's words.
    pub reply: Vec<u64>,
    /// Round trips made so far.
    pub round_trips: u64,
}

fn transport(what: &str, e: impl std::fmt::Debug) -> Fmi2Error {
    Fmi2Error::fatal(format!("{what}: {e:?}"))
}

impl Connection {
    /// Spawns `program` serving at a fresh `endpoint`, with `source_args` naming what it
    /// serves, and returns at once: the host starts while the master goes on;
    /// [`Connection::wait_ready`] before the first call.
    pub fn start(
        program: &HostCommand,
        source_args: &[String],
        endpoint: Endpoint,
        settings: &ProcessSettings,
    ) -> Result<Connection, Fmi2Error> {
        let node = settings
            .domain
            .node("spine-master", SignalHandlingMode::Disabled)
            .map_err(Fmi2Error::fatal)?;
        // The master creates the services and its ports first, so the host's ready
        // notification and its first response have somewhere to go.
        let services = endpoint
            .open(&node, Open::OrCreate)
            .map_err(Fmi2Error::fatal)?;
        let ports = services.client_ports().map_err(Fmi2Error::fatal)?;
        let mut cmd = Command::new(&program.program);
        cmd.args(&program.leading_args)
            .arg("--service")
            .arg(&endpoint.base)
            .arg("--once")
            .arg("--parent")
            .arg(std::process::id().to_string())
            .args(source_args)
            .stdin(Stdio::null());
        if let Some(d) = &settings.domain.name {
            cmd.arg("--domain").arg(d);
        }
        let child = cmd
            .spawn()
            .map_err(|e| Fmi2Error::fatal(format!("cannot start {program}: {e}")))?;
        Ok(Connection {
            node,
            services,
            ports,
            peer: Peer::Child(child),
            settings: settings.clone(),
            endpoint,
            ready: false,
            reply: Vec::new(),
            round_trips: 0,
        })
    }

    /// Waits until a started host announces that it serves (at once when it did).
    pub fn wait_ready(&mut self) -> Result<(), Fmi2Error> {
        let started = Instant::now();
        while !self.ready {
            let n = match self
                .ports
                .listener
                .timed_wait(|_| {}, self.settings.liveness_check)
            {
                Err(ListenerWaitError::InterruptSignal) => 0,
                r => r.map_err(|e| transport("waiting for the host to start", e))?,
            };
            if n > 0 {
                self.ready = true;
                break;
            }
            self.check_alive()?;
            if started.elapsed() > self.settings.startup_timeout {
                self.kill();
                return Err(Fmi2Error::fatal(format!(
                    "the host did not start serving \"{}\" within {} s",
                    self.endpoint.base,
                    self.settings.startup_timeout.as_secs_f64()
                )));
            }
        }
        Ok(())
    }

    /// Connects to a host started by hand at `endpoint`.
    pub fn attach(endpoint: Endpoint, settings: &ProcessSettings) -> Result<Connection, String> {
        let node = settings
            .domain
            .node("spine-master", SignalHandlingMode::Disabled)?;
        let services = endpoint.open(&node, Open::Existing)?;
        if services.servers() == 0 {
            return Err(format!("no host serves \"{}\" any more", endpoint.base));
        }
        let ports = services.client_ports()?;
        Ok(Connection {
            node,
            services,
            ports,
            peer: Peer::Attached,
            settings: settings.clone(),
            endpoint,
            ready: true,
            reply: Vec::new(),
            round_trips: 0,
        })
    }

    /// Who answers, for messages.
    pub fn describe_peer(&self) -> String {
        match &self.peer {
            Peer::Child(c) => format!("host process {} at \"{}\"", c.id(), self.endpoint.base),
            Peer::Attached => format!("host at \"{}\"", self.endpoint.base),
        }
    }

    /// Whether the host still runs (a dead one's leftovers are cleaned up).
    pub fn is_alive(&mut self) -> bool {
        self.check_alive().is_ok()
    }

    /// Err when the host is gone (and then its leftovers are cleaned up).
    fn check_alive(&mut self) -> Result<(), Fmi2Error> {
        let gone = match &mut self.peer {
            Peer::Child(child) => match child.try_wait() {
                Ok(Some(status)) => Some(format!("exited ({})", exit_text(status))),
                Ok(None) => None,
                Err(e) => Some(format!("cannot be watched: {e}")),
            },
            Peer::Attached => {
                self.node.try_cleanup_dead_nodes();
                (self.services.servers() == 0).then(|| "stopped serving".to_string())
            }
        };
        match gone {
            None => Ok(()),
            Some(why) => {
                // What the dead host left in shared memory goes now, not at the next start.
                self.node.try_cleanup_dead_nodes();
                Err(Fmi2Error::fatal(format!("{} {why}", self.describe_peer())))
            }
        }
    }

    /// One round trip: sends `header` and `words`, waits for the reply (its words land in
    /// [`Connection::reply`]), within [`ProcessSettings::timeout`].
    pub fn call(&mut self, header: &CallHeader, words: &[u64]) -> Result<ReplyHeader, Fmi2Error> {
        let mut request = self
            .ports
            .client
            .loan_slice_uninit(words.len())
            .map_err(|e| transport("loaning a request", e))?;
        *request.user_header_mut() = *header;
        let pending = request
            .write_from_slice(words)
            .send()
            .map_err(|e| transport("sending a request", e))?;
        self.ports
            .notifier
            .notify()
            .map_err(|e| transport("notifying the host", e))?;
        self.round_trips += 1;
        let started = Instant::now();
        loop {
            if let Some(response) = pending
                .receive()
                .map_err(|e| transport("receiving a response", e))?
            {
                self.reply.clear();
                self.reply.extend_from_slice(response.payload());
                return Ok(*response.user_header());
            }
            let waited = started.elapsed();
            if waited < self.settings.spin {
                std::hint::spin_loop();
                continue;
            }
            if waited >= self.settings.timeout {
                let who = self.describe_peer();
                self.kill();
                return Err(Fmi2Error::fatal(format!(
                    "{who} did not answer within the timeout of {} s (it was stopped)",
                    self.settings.timeout.as_secs_f64()
                )));
            }
            let slice = self
                .settings
                .liveness_check
                .min(self.settings.timeout - waited);
            let n = match self.ports.listener.timed_wait(|_| {}, slice) {
                // a signal that did not end this process: just look again
                Err(ListenerWaitError::InterruptSignal) => 0,
                r => r.map_err(|e| transport("waiting for a response", e))?,
            };
            if n == 0 {
                self.check_alive()?;
            }
        }
    }

    /// Stops a spawned host at once and removes what it left.
    pub fn kill(&mut self) {
        if let Peer::Child(child) = &mut self.peer {
            let _ = child.kill();
            let _ = child.wait();
            self.node.try_cleanup_dead_nodes();
        }
    }

    /// Tells a spawned host that it is needed no more and waits for it to exit.
    pub fn exit(&mut self) {
        let header = CallHeader {
            call: Call::Exit as u32,
            ..Default::default()
        };
        if self.wait_ready().is_ok() && self.call(&header, &[]).is_ok() {
            self.close();
        }
    }

    /// After [`Call::Exit`] was answered: a spawned host exits by itself; wait for it
    /// briefly (it takes a few ms), then stop it.
    fn close(&mut self) {
        if let Peer::Child(child) = &mut self.peer {
            let until = Instant::now() + Duration::from_millis(500);
            while Instant::now() < until {
                if let Ok(Some(_)) = child.try_wait() {
                    self.node.try_cleanup_dead_nodes();
                    return;
                }
                std::thread::sleep(Duration::from_millis(2));
            }
            self.kill();
        }
    }
}

impl Drop for Connection {
    fn drop(&mut self) {
        // Never leave a spawned host behind.
        self.kill();
    }
}

fn exit_text(status: std::process::ExitStatus) -> String {
    use std::os::unix::process::ExitStatusExt;
    match (status.code(), status.signal()) {
        (Some(c), _) => format!("exit code {c}"),
        (None, Some(9)) => "killed by signal 9, SIGKILL".to_string(),
        (None, Some(s)) => format!("killed by signal {s}"),
        _ => status.to_string(),
    }
}
