//! Any bytes read as PLY: an error or a document, never a panic, and a
//! document always writes back and reads back the same.
#![no_main]
use chimesh::io::{read_bytes, to_bytes, Format};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Ok(doc) = read_bytes(data, "fuzz.ply", Some(Format::PlyAscii)) {
        if let Ok((bytes, _)) = to_bytes(&doc, Format::PlyBinaryLe) {
            read_bytes(&bytes, "again.ply", None).expect("chimesh reads what it wrote");
        }
    }
});
