//! Prints the calculators as the index lists them, one a line:
//! `chapter<TAB>section<TAB>id`, chapters in order. Read at build time by
//! tools/shell.mjs, which writes the static page shell painted before the
//! wasm runs.

fn main() {
    for (chapter, calcs) in impacts_core::calculators::chapters() {
        for calc in calcs {
            println!("{chapter}\t{}\t{}", calc.section, calc.id);
        }
    }
}
