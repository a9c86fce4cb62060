//! Marks Casting.so NODELETE (`-z nodelete`): fmpy unloads an FMU's library in
//! fmi2FreeInstance and loads it again for the next instance. The model's tables
//! (the variable table behind modelDescription.xml, the parameter registry) are built
//! once per load in `OnceLock`s; if dlclose really unmapped the library, every
//! load/free cycle would leak them (~130 kB). With NODELETE, dlclose keeps the mapping
//! and a reload finds the tables already built: the cycle costs nothing.
fn main() {
    println!("cargo:rustc-cdylib-link-arg=-Wl,-z,nodelete");
}
