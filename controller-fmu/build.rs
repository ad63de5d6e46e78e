//! The FMU's shared library stays loaded once a master has loaded it (`-z nodelete`): masters
//! that unload it after every instance (fmpy's freeInstance does) would otherwise leak the
//! interface tables built on first use at every reload.

fn main() {
    if std::env::var("CARGO_CFG_TARGET_OS").as_deref() == Ok("linux") {
        println!("cargo:rustc-cdylib-link-arg=-Wl,-z,nodelete");
    }
}
