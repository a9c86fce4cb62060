//! A progress bar over simulated time for long runs. Quiet when stdout is not a
//! terminal (CI logs, pipes, `> log.txt`), so logs hold no control characters.

use std::io::IsTerminal;

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};

/// Progress over simulated time, `0 ..= end_time` seconds.
pub struct Progress {
    bar: ProgressBar,
    end_time: f64,
}

/// Ticks of the bar per simulated run: fine enough to move smoothly, coarse enough
/// that updating it costs nothing next to a solver step.
const TICKS: u64 = 1000;

impl Progress {
    /// A bar labelled `label` (e.g. the scene name); drawn only if stdout is a terminal.
    pub fn start(label: &str, end_time: f64) -> Self {
        Self::with_target(label, end_time, std::io::stdout().is_terminal())
    }

    /// As [`Progress::start`], with the terminal decision made by the caller (tests).
    pub fn with_target(label: &str, end_time: f64, visible: bool) -> Self {
        let target = if visible {
            ProgressDrawTarget::stdout()
        } else {
            ProgressDrawTarget::hidden()
        };
        let bar = ProgressBar::with_draw_target(Some(TICKS), target);
        // The template is a constant known to be valid; fall back to the default style
        // rather than fail a run over a cosmetic.
        let style = ProgressStyle::with_template(
            "{prefix} [{bar:40}] {msg} elapsed {elapsed_precise}, eta {eta}",
        )
        .unwrap_or_else(|_| ProgressStyle::default_bar())
        .progress_chars("=> ");
        bar.set_style(style);
        bar.set_prefix(label.to_string());
        Self {
            bar,
            end_time: if end_time > 0.0 { end_time } else { 1.0 },
        }
    }

    /// The solver has reached simulated time `time` (s).
    pub fn set_time(&self, time: f64) {
        let f = (time / self.end_time).clamp(0.0, 1.0);
        self.bar.set_position((f * TICKS as f64) as u64);
        self.bar
            .set_message(format!("t = {time:.3} s / {:.3} s", self.end_time));
    }

    /// Whether the bar is drawn (false when stdout is not a terminal).
    pub fn is_visible(&self) -> bool {
        !self.bar.is_hidden()
    }

    /// Removes the bar from the terminal (the summary follows it).
    pub fn finish(self) {
        self.bar.finish_and_clear();
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hidden_when_not_a_terminal() {
        let p = Progress::with_target("plate", 100.0, false);
        assert!(!p.is_visible());
        p.set_time(50.0);
        assert_eq!(p.bar.position(), TICKS / 2);
        p.set_time(1e9);
        assert_eq!(p.bar.position(), TICKS);
        p.finish();
    }

    #[test]
    fn under_cargo_test_stdout_is_captured_so_start_is_quiet() {
        // cargo test pipes stdout; `start` must pick the hidden target there.
        if !std::io::stdout().is_terminal() {
            assert!(!Progress::start("x", 1.0).is_visible());
        }
    }
}
