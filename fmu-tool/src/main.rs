//! `fmu-tool xml DIR`: writes the generated model descriptions into DIR (modelDescription/).
//! `fmu-tool signals FILE`: writes the signal table of both FMUs as Markdown (docs/signals.md).
//! `fmu-tool pack LIBDIR OUTDIR`: packs both FMUs from the shared libraries built in LIBDIR,
//! then the pair as `OUTDIR/CUC_System.ssp` with the OSP system files beside it.

mod system_structure;

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use fmi_export::archive::{pack_fmu, shared_library_extension};
use fmi_export::model_description::model_description;
use signals::Interface;

/// Each FMU: its interface and the crate library name cargo gives its shared library.
fn fmus() -> [(&'static Interface, &'static str); 2] {
    [(signals::engine::interface(), "chd622v20_engine"), (signals::controller::interface(), "cuc_controller")]
}

fn write_xml(dir: &Path) -> Result<(), String> {
    std::fs::create_dir_all(dir).map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
    for (interface, _) in fmus() {
        let path = dir.join(format!("{}.xml", interface.info.model_name));
        std::fs::write(&path, model_description(interface)).map_err(|e| format!("cannot write {}: {e}", path.display()))?;
        println!("wrote {}", path.display());
    }
    Ok(())
}

fn write_signals(path: &Path) -> Result<(), String> {
    let text = fmi_export::documentation::signals_document(&fmus().map(|(interface, _)| interface));
    std::fs::write(path, text).map_err(|e| format!("cannot write {}: {e}", path.display()))?;
    println!("wrote {}", path.display());
    Ok(())
}

fn pack(lib_dir: &Path, out_dir: &Path) -> Result<(), String> {
    for (interface, crate_lib) in fmus() {
        let prefix = if cfg!(windows) { "" } else { "lib" };
        let library = lib_dir.join(format!("{prefix}{crate_lib}.{}", shared_library_extension()));
        let fmu = out_dir.join(format!("{}.fmu", interface.info.model_name));
        let table = interface_table(interface);
        pack_fmu(interface, &library, &[("interface.tsv", table.into_bytes())], &fmu)?;
        println!("packed {}", fmu.display());
    }
    system_structure::write(out_dir)
}

/// The variable table as tab-separated text, for tools that want it without parsing XML.
fn interface_table(interface: &Interface) -> String {
    let mut out = String::from("name\tvalue_reference\ttype\tcausality\tunit\tdescription\n");
    for v in &interface.variables {
        out.push_str(&format!(
            "{}\t{}\t{:?}\t{:?}\t{}\t{}\n",
            v.name,
            v.value_reference,
            v.var_type(),
            v.causality,
            v.signal.unit.map(|u| u.name).unwrap_or(""),
            v.description
        ));
    }
    out
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let result = match args.iter().map(String::as_str).collect::<Vec<_>>().as_slice() {
        ["xml", dir] => write_xml(&PathBuf::from(dir)),
        ["signals", file] => write_signals(&PathBuf::from(file)),
        ["pack", lib_dir, out_dir] => pack(&PathBuf::from(lib_dir), &PathBuf::from(out_dir)),
        _ => Err("usage: fmu-tool xml DIR | fmu-tool signals FILE | fmu-tool pack LIBDIR OUTDIR".into()),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(message) => {
            eprintln!("fmu-tool: {message}");
            ExitCode::FAILURE
        }
    }
}
