//! Unpacking the app's wasm, a tiny wasm module of its own (see unpack.js): the LZMA decoder
//! ([`lzma`]) and the joining of the code streams the packer split the module into
//! ([`code_streams`]). The splitting itself runs natively, in the build (the `wasm-split`
//! program beside this file).
#![cfg_attr(target_arch = "wasm32", no_std)]

pub mod code_streams;
#[cfg(target_arch = "wasm32")]
mod lzma;

#[cfg(target_arch = "wasm32")]
#[panic_handler]
fn panic(_: &core::panic::PanicInfo) -> ! {
    core::arch::wasm32::unreachable()
}
