//! Packs an FMU: modelDescription.xml, the shared library under binaries/<platform>/,
//! documentation/index.html and resources/, all derived from the signal table.

use std::fs::File;
use std::io::Write;
use std::path::Path;

use signals::Interface;
use zip::write::SimpleFileOptions;
use zip::{CompressionMethod, ZipWriter};

use crate::documentation::index_html;
use crate::model_description::model_description;

/// FMI 2.0 platform folder of the machine building the FMU.
pub fn platform_folder() -> &'static str {
    match (std::env::consts::OS, std::env::consts::ARCH) {
        ("linux", "x86_64") => "linux64",
        ("linux", "x86") => "linux32",
        ("windows", "x86_64") => "win64",
        ("macos", _) => "darwin64",
        _ => "linux64",
    }
}

pub fn shared_library_extension() -> &'static str {
    match std::env::consts::OS {
        "windows" => "dll",
        "macos" => "dylib",
        _ => "so",
    }
}

/// Writes `fmu_path` from the interface, the built shared library and extra resource files.
pub fn pack_fmu(interface: &Interface, library: &Path, resources: &[(&str, Vec<u8>)], fmu_path: &Path) -> Result<(), String> {
    let library_bytes =
        std::fs::read(library).map_err(|e| format!("cannot read the shared library {}: {e}", library.display()))?;
    if let Some(dir) = fmu_path.parent() {
        std::fs::create_dir_all(dir).map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
    }
    let file = File::create(fmu_path).map_err(|e| format!("cannot create {}: {e}", fmu_path.display()))?;
    let mut zip = ZipWriter::new(file);
    let options = SimpleFileOptions::default().compression_method(CompressionMethod::Deflated);
    let binary = format!(
        "binaries/{}/{}.{}",
        platform_folder(),
        interface.info.model_identifier,
        shared_library_extension()
    );
    let mut entries: Vec<(String, Vec<u8>)> = vec![
        ("modelDescription.xml".into(), model_description(interface).into_bytes()),
        (binary, library_bytes),
        ("documentation/index.html".into(), index_html(interface).into_bytes()),
    ];
    for (name, bytes) in resources {
        entries.push((format!("resources/{name}"), bytes.clone()));
    }
    for (name, bytes) in entries {
        zip.start_file(name.as_str(), options).map_err(|e| format!("cannot add {name}: {e}"))?;
        zip.write_all(&bytes).map_err(|e| format!("cannot write {name}: {e}"))?;
    }
    zip.finish().map_err(|e| format!("cannot finish {}: {e}", fmu_path.display()))?;
    Ok(())
}
