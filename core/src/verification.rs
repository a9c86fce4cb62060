//! Verification and benchmark entry points (reused by `castfmu bench`).
pub fn placeholder() {}
