//! Any bytes read as OBJ: an error or a document, never a panic.
#![no_main]
use chimesh::io::{read_bytes, to_bytes, Format};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Ok(doc) = read_bytes(data, "fuzz.obj", Some(Format::Obj)) {
        let _ = to_bytes(&doc, Format::Obj);
    }
});
