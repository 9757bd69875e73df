//! [`HostPool`]: the spawned hosts of one [`crate::RemoteSource`] that serve no instance
//! now. A freed instance's host goes back to the pool and serves the source's next
//! instance (the next trial of a study) without a new process start; a host started ahead
//! ([`crate::RemoteSource`]'s `prepare`) waits there until an instance needs it. When the
//! last user of the pool is gone, its hosts are told to exit ([`Connection::exit`]).

use crate::connection::Connection;
use std::ops::{Deref, DerefMut};
use std::sync::{Arc, Mutex};

/// A host that serves no instance.
struct Idle {
    conn: Connection,
    /// Its model description was checked against the master's (a host started ahead is not
    /// checked until it is taken).
    checked: bool,
}

/// Idle spawned hosts of one source.
pub struct HostPool {
    idle: Mutex<Vec<Idle>>,
    /// A host may serve another instance after one was freed (not for an FMU that declares
    /// `canBeInstantiatedOnlyOncePerProcess`).
    reuse: bool,
}

impl std::fmt::Debug for HostPool {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("HostPool")
            .field("idle", &self.idle().len())
            .finish()
    }
}

impl HostPool {
    /// An empty pool; with `reuse`, freed instances' hosts serve the next instances.
    pub fn new(reuse: bool) -> Self {
        Self {
            idle: Mutex::new(Vec::new()),
            reuse,
        }
    }

    fn idle(&self) -> std::sync::MutexGuard<'_, Vec<Idle>> {
        // a panic elsewhere while the lock was held leaves a valid list
        self.idle.lock().unwrap_or_else(|e| e.into_inner())
    }

    /// Whether no host is idle.
    pub fn is_empty(&self) -> bool {
        self.idle().is_empty()
    }

    /// Adds a host that never served an instance; `checked` when its model description is
    /// known to be the master's.
    pub fn put(&self, conn: Connection, checked: bool) {
        self.idle().push(Idle { conn, checked });
    }

    /// Takes back the host of a freed instance, or tells it to exit when hosts are not
    /// reused.
    fn give_back(&self, mut conn: Connection) {
        if self.reuse {
            self.put(conn, true);
        } else {
            conn.exit();
        }
    }

    /// The host idle longest that still runs, and whether it was checked (dead ones are
    /// dropped, which cleans up what they left).
    pub fn take(&self) -> Option<(Connection, bool)> {
        loop {
            let mut idle = {
                let mut list = self.idle();
                if list.is_empty() {
                    return None;
                }
                list.remove(0)
            };
            if idle.conn.is_alive() {
                return Some((idle.conn, idle.checked));
            }
        }
    }
}

impl Drop for HostPool {
    fn drop(&mut self) {
        for mut idle in self.idle().drain(..) {
            idle.conn.exit();
        }
    }
}

/// A pooled host lent to one instance: it goes back to the pool when dropped after
/// [`Lease::give_back`] (the instance was freed), and is stopped otherwise (a transport
/// failure, or a host that failed).
pub struct Lease {
    conn: Option<Connection>,
    pool: Option<Arc<HostPool>>,
    give_back: bool,
}

impl Lease {
    /// `conn` lent from `pool` (`None`: a host started by hand, never pooled).
    pub fn new(conn: Connection, pool: Option<Arc<HostPool>>) -> Self {
        Self {
            conn: Some(conn),
            pool,
            give_back: false,
        }
    }

    /// The instance was freed and the host answered: it can serve the next one.
    pub fn give_back(&mut self) {
        self.give_back = true;
    }
}

impl Deref for Lease {
    type Target = Connection;
    fn deref(&self) -> &Connection {
        self.conn
            .as_ref()
            .expect("a lease holds its connection until dropped")
    }
}

impl DerefMut for Lease {
    fn deref_mut(&mut self) -> &mut Connection {
        self.conn
            .as_mut()
            .expect("a lease holds its connection until dropped")
    }
}

impl Drop for Lease {
    fn drop(&mut self) {
        if let (Some(conn), Some(pool), true) = (self.conn.take(), &self.pool, self.give_back) {
            pool.give_back(conn);
        }
    }
}
