//! `wasm-split <module.wasm> <out>`: writes the split form of a module (the code streams, see
//! `code_streams.rs`) for the packer, after checking that joining it gives the module back.

use std::{env, fs, process::ExitCode};

// The module itself, not the library: the library is only a cdylib, which keeps the unpacker
// built with link-time optimisation (a crate that is an rlib too loses it, and the unpacker
// doubles in size).
#[path = "code_streams.rs"]
mod code_streams;

use code_streams::{join, split};

fn main() -> ExitCode {
    let args: Vec<String> = env::args().skip(1).collect();
    let [input, output] = args.as_slice() else {
        eprintln!("usage: wasm-split <module.wasm> <out>");
        return ExitCode::from(2);
    };
    let module = match fs::read(input) {
        Ok(module) => module,
        Err(e) => {
            eprintln!("wasm-split: {input}: {e}");
            return ExitCode::FAILURE;
        }
    };
    let split = match split(&module) {
        Ok(split) => split,
        Err(e) => {
            eprintln!("wasm-split: {input}: {e:?}");
            return ExitCode::FAILURE;
        }
    };
    let mut joined = vec![0; module.len()];
    if join(&split, &mut joined) != Ok(()) || joined != module {
        eprintln!("wasm-split: {input}: joining the split form does not give the module back");
        return ExitCode::FAILURE;
    }
    if let Err(e) = fs::write(output, &split) {
        eprintln!("wasm-split: {output}: {e}");
        return ExitCode::FAILURE;
    }
    ExitCode::SUCCESS
}
