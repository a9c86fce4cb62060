//! What a run costs the machine beyond its wall time: the CPU time of the process.

/// CPU time this process has used so far, user + system over all threads (s), from
/// Linux's /proc/self/stat (clock ticks of USER_HZ = 100, the fixed unit of that
/// interface); `None` elsewhere. On a machine shared with other jobs a run's CPU
/// time is a steadier cost than its wall time.
pub fn process_cpu_time() -> Option<f64> {
    let stat = std::fs::read_to_string("/proc/self/stat").ok()?;
    parse_cpu_ticks(&stat).map(|ticks| ticks as f64 / 100.0)
}

/// utime + stime (fields 14 and 15) of a /proc/<pid>/stat line; the command name
/// (field 2, in parentheses) may hold spaces, so fields are counted after its `)`.
fn parse_cpu_ticks(stat: &str) -> Option<u64> {
    let rest = &stat[stat.rfind(')')? + 1..];
    let fields: Vec<&str> = rest.split_whitespace().collect();
    let utime: u64 = fields.get(11)?.parse().ok()?;
    let stime: u64 = fields.get(12)?.parse().ok()?;
    Some(utime + stime)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cpu_ticks_are_fields_14_and_15_after_the_command_name() {
        let line = "4242 (cast fmu) R 1 4242 4242 0 -1 4194304 500 0 0 0 1234 56 0 0 20 0 1 0";
        assert_eq!(parse_cpu_ticks(line), Some(1290));
        assert_eq!(parse_cpu_ticks("garbage"), None);
        assert!(process_cpu_time().is_some_and(|t| t >= 0.0));
    }
}
