//! How much more memory this process can use, so that a job too big for
//! the machine is refused before it starts instead of aborting half-way
//! (Rust aborts on a failed allocation; under a cgroup limit the kernel
//! kills the process instead).
//!
//! [`available`] is the smallest of three limits, each read only where it
//! exists (Linux; elsewhere none is found and [`available`] returns `None`):
//!
//! - **`MemAvailable`** from `/proc/meminfo`: what the kernel estimates can
//!   be allocated without swapping (free memory plus reclaimable cache).
//! - **The cgroup limit** minus the cgroup's current use: cgroup v2
//!   `/sys/fs/cgroup/memory.max` and `memory.current`, else cgroup v1
//!   `/sys/fs/cgroup/memory/memory.limit_in_bytes` and `memory.usage_in_bytes`.
//!   The use counts page cache the kernel would reclaim before failing, so
//!   its inactive file pages (`inactive_file`, v1 `total_inactive_file`, in
//!   `memory.stat`) are not counted — the "working set" container runtimes report.
//! - **`RLIMIT_AS`** (`ulimit -v`) minus the address space already mapped
//!   (`VmSize` in `/proc/self/status`): a reservation beyond it fails
//!   even when the pages would never be touched.
//!
//! The figures are a snapshot: other processes may take memory meanwhile,
//! so a job near the limit can still fail. Callers compare an estimate
//! against [`Available::bytes`] and let the user override the check.

use std::fmt;

/// Which limit [`available`] found smallest.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum Limit {
    /// `/proc/meminfo` `MemAvailable`.
    MemAvailable,
    /// The cgroup memory limit minus the cgroup's working set.
    Cgroup,
    /// `RLIMIT_AS` minus the mapped address space.
    AddressSpace,
}

impl fmt::Display for Limit {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Limit::MemAvailable => "MemAvailable in /proc/meminfo",
            Limit::Cgroup => "the cgroup memory limit minus current use",
            Limit::AddressSpace => "RLIMIT_AS (ulimit -v) minus the mapped address space",
        })
    }
}

/// The memory this process may still allocate, and the limit that says so.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Available {
    /// Bytes that may still be allocated.
    pub bytes: u64,
    /// Which limit gave [`Available::bytes`].
    pub limited_by: Limit,
}

/// The smallest of the limits in the [module docs](self); `None` when none
/// of them can be read.
pub fn available() -> Option<Available> {
    [
        mem_available().map(|b| (b, Limit::MemAvailable)),
        cgroup_room().map(|b| (b, Limit::Cgroup)),
        address_space_room().map(|b| (b, Limit::AddressSpace)),
    ]
    .into_iter()
    .flatten()
    .min_by_key(|&(bytes, _)| bytes)
    .map(|(bytes, limited_by)| Available { bytes, limited_by })
}

/// A byte count for messages: "512 B", "3.8 KiB", "42.5 GiB", "2.1e6 TiB".
///
/// ```
/// assert_eq!(chimesh::memory::human(512.0), "512 B");
/// assert_eq!(chimesh::memory::human(3.0 * 1024.0 * 1024.0), "3.0 MiB");
/// ```
pub fn human(bytes: f64) -> String {
    const UNITS: [&str; 5] = ["B", "KiB", "MiB", "GiB", "TiB"];
    let mut v = bytes;
    let mut unit = 0;
    while v >= 1024.0 && unit + 1 < UNITS.len() {
        v /= 1024.0;
        unit += 1;
    }
    match (unit, v) {
        (0, _) => format!("{v:.0} B"),
        (_, v) if v >= 1e4 => format!("{v:.2e} {}", UNITS[unit]),
        _ => format!("{v:.1} {}", UNITS[unit]),
    }
}

fn read(path: &str) -> Option<String> {
    std::fs::read_to_string(path).ok()
}

fn mem_available() -> Option<u64> {
    kib_field(&read("/proc/meminfo")?, "MemAvailable:")
}

fn cgroup_room() -> Option<u64> {
    let v2 = (
        "/sys/fs/cgroup/memory.max",
        "/sys/fs/cgroup/memory.current",
        "/sys/fs/cgroup/memory.stat",
        "inactive_file",
    );
    let v1 = (
        "/sys/fs/cgroup/memory/memory.limit_in_bytes",
        "/sys/fs/cgroup/memory/memory.usage_in_bytes",
        "/sys/fs/cgroup/memory/memory.stat",
        "total_inactive_file",
    );
    [v2, v1].into_iter().find_map(|(max, current, stat, key)| {
        let limit = cgroup_limit(&read(max)?)?;
        let used = read(current)?.trim().parse::<u64>().ok()?;
        let reclaimable = read(stat).and_then(|s| stat_field(&s, key)).unwrap_or(0);
        Some(limit.saturating_sub(used.saturating_sub(reclaimable)))
    })
}

/// A cgroup limit file's value; `None` for no limit (v2 `max`, or v1's
/// "unlimited", a page-rounded `i64::MAX`).
fn cgroup_limit(text: &str) -> Option<u64> {
    let v = text.trim().parse::<u64>().ok()?;
    (v < 1 << 62).then_some(v)
}

fn address_space_room() -> Option<u64> {
    let mut lim = libc::rlimit {
        rlim_cur: 0,
        rlim_max: 0,
    };
    // SAFETY: getrlimit writes one rlimit into the struct we own.
    let ok = unsafe { libc::getrlimit(libc::RLIMIT_AS, &mut lim) } == 0;
    if !ok || lim.rlim_cur == libc::RLIM_INFINITY {
        return None;
    }
    let mapped = read("/proc/self/status").and_then(|s| kib_field(&s, "VmSize:"));
    Some(lim.rlim_cur.saturating_sub(mapped.unwrap_or(0)))
}

/// `key   123 kB` in /proc's key-value files, in bytes.
fn kib_field(text: &str, key: &str) -> Option<u64> {
    let line = text.lines().find(|l| l.starts_with(key))?;
    let kib = line[key.len()..]
        .split_whitespace()
        .next()?
        .parse::<u64>()
        .ok()?;
    kib.checked_mul(1024)
}

/// `key 123` in a cgroup `memory.stat`, in bytes.
fn stat_field(text: &str, key: &str) -> Option<u64> {
    text.lines().find_map(|l| {
        let (k, v) = l.split_once(' ')?;
        (k == key).then(|| v.trim().parse().ok()).flatten()
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn proc_and_cgroup_files_parse() {
        let meminfo =
            "MemTotal:       24000000 kB\nMemFree:  100 kB\nMemAvailable:   23773500 kB\n";
        assert_eq!(kib_field(meminfo, "MemAvailable:"), Some(23_773_500 * 1024));
        assert_eq!(kib_field(meminfo, "VmSize:"), None);
        assert_eq!(cgroup_limit("max\n"), None);
        assert_eq!(cgroup_limit("9223372036854771712\n"), None);
        assert_eq!(cgroup_limit("4294967296\n"), Some(1 << 32));
        let stat = "anon 10\nfile 300\ninactive_file 200\nactive_file 100\n";
        assert_eq!(stat_field(stat, "inactive_file"), Some(200));
        assert_eq!(stat_field(stat, "total_inactive_file"), None);
    }

    #[test]
    fn some_limit_is_found_on_linux() {
        if cfg!(target_os = "linux") {
            let a = available().expect("/proc/meminfo exists on Linux");
            assert!(a.bytes > 0, "{a:?}");
        }
    }

    #[test]
    fn human_sizes() {
        assert_eq!(human(512.0), "512 B");
        assert_eq!(human(1536.0), "1.5 KiB");
        assert_eq!(human(9.7e9), "9.0 GiB");
        assert_eq!(human(1e40), "9.09e27 TiB");
    }
}
