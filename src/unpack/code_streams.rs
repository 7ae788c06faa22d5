//! The app's wasm rewritten for the packer: the function bodies of the code section pulled apart
//! into streams of one kind each (opcodes, local indices, called functions, constants, memory
//! offsets …), stored one after the other. LZMA finds far more repeats in a stream of opcodes
//! alone, or of local indices alone, than in the instructions that interleave them: the app's
//! wasm packs 5 % smaller this way (tools/post-build.mjs has the figures).
//!
//! The bytes are moved, never re-encoded: every immediate is copied as it stands in the module,
//! so [`join`] gives back exactly the module [`split`] was given. One walk over the instructions
//! ([`code`]) serves both directions: it reads each byte from one side and writes it to the
//! other, so the two cannot disagree on the grammar.
//!
//! The split form: a header of little-endian `u32` lengths (the module up to the code section's
//! contents, each stream in [`Stream`] order, the module after the code section), then those
//! parts in that order.
//!
//! The instruction set is WebAssembly 2.0's without SIMD: what the app is built with (the
//! target's default features; Rust's wasm32 target does not turn on SIMD). Anything else fails
//! the split with its opcode, and so fails the build, never the page.

/// The kinds of bytes a function body holds, each gathered into a stream of its own.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Stream {
    /// Opcodes, the sub-opcodes of the `0xFC` prefix and the alignment of memory accesses
    /// (which go with their opcode).
    Op,
    MemoryOffset,
    Local,
    Global,
    /// The functions of `call` and `ref.func`.
    Function,
    I32,
    I64,
    /// `f32.const` and `f64.const` bytes.
    Float,
    /// Branch depths, `br_table`'s too.
    Branch,
    BlockType,
    /// The rest: function and local counts, types, tables, memories, segments.
    Other,
    /// The size of each function body.
    BodySize,
}

/// How many streams there are.
pub const STREAMS: usize = 12;

/// The header's length: the prefix, each stream and the suffix.
pub const HEADER: usize = 4 * (STREAMS + 2);

/// Why a split or a join failed.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Error {
    /// Not a wasm module of version 1, or one without a code section.
    NotAModule,
    /// An opcode outside the instruction set above, at this offset of the module.
    UnknownOpcode { opcode: u32, at: usize },
    /// A body ran past its size, a number past ten bytes, or a section past the module.
    Malformed { at: usize },
    /// A stream, or the output, ran out before the code did.
    CutShort,
    /// The parts' lengths do not add up.
    Lengths,
}

/// One side of the walk: moves a byte of `stream` between the module and the stream, and
/// returns it.
trait Direction {
    fn byte(&mut self, stream: Stream) -> Result<u8, Error>;
    /// Where the walk is in the module.
    fn at(&self) -> usize;
}

/// Moves one LEB128 number, of at most ten bytes, and returns its value. Never inlined: the
/// compiler would make a copy for each stream (the unpacker's code three times as large).
#[inline(never)]
fn leb(d: &mut impl Direction, stream: Stream) -> Result<u64, Error> {
    let mut value = 0u64;
    for shift in (0..64).step_by(7) {
        let byte = d.byte(stream)?;
        value |= u64::from(byte & 0x7f) << shift;
        if byte & 0x80 == 0 {
            return Ok(value);
        }
    }
    Err(Error::Malformed { at: d.at() })
}

/// Moves the contents of a code section that end at `end` in the module.
fn code(d: &mut impl Direction, end: usize) -> Result<(), Error> {
    use Stream::*;
    let functions = leb(d, Other)?;
    for _ in 0..functions {
        let size = leb(d, BodySize)?;
        let body_end = usize::try_from(size)
            .ok()
            .and_then(|size| d.at().checked_add(size))
            .filter(|&body_end| body_end <= end)
            .ok_or(Error::Malformed { at: d.at() })?;
        let local_groups = leb(d, Other)?;
        for _ in 0..local_groups {
            leb(d, Other)?;
            d.byte(Other)?;
        }
        while d.at() < body_end {
            instruction(d)?;
        }
        if d.at() != body_end {
            return Err(Error::Malformed { at: d.at() });
        }
    }
    if d.at() == end {
        Ok(())
    } else {
        Err(Error::Malformed { at: d.at() })
    }
}

/// What follows an opcode in the instruction set: the grammar of the walk, one entry per
/// opcode (a table rather than code: the unpacker stays small and fast).
#[derive(Clone, Copy)]
enum Immediates {
    None,
    /// One LEB128 number of the stream.
    Number(Stream),
    /// Two LEB128 numbers of the stream.
    Numbers(Stream),
    /// That many bytes of the stream.
    Bytes(u8, Stream),
    /// `br_table`: a count, that many depths and the default one.
    BranchTable,
    /// `select` with its types: a count and that many types.
    TypedSelect,
    /// A load or a store: alignment and offset.
    MemoryAccess,
    /// The `0xFC` prefix: a sub-opcode, then what it takes ([`prefixed`]).
    Prefix,
    Unknown,
}

/// What follows `opcode`.
const fn immediates(opcode: u8) -> Immediates {
    use Immediates::*;
    use Stream::*;
    match opcode {
        // unreachable, nop, else, end, return, drop, select, ref.is_null, the numeric
        // instructions (sign extension included).
        0x00 | 0x01 | 0x05 | 0x0b | 0x0f | 0x1a | 0x1b | 0xd1 | 0x45..=0xc4 => None,
        // block, loop, if
        0x02..=0x04 => Number(BlockType),
        // br, br_if
        0x0c | 0x0d => Number(Branch),
        0x0e => BranchTable,
        // call, ref.func
        0x10 | 0xd2 => Number(Function),
        // call_indirect: type, table
        0x11 => Numbers(Other),
        0x1c => TypedSelect,
        0x20..=0x22 => Number(Local),
        0x23 | 0x24 => Number(Global),
        // table.get, table.set, ref.null
        0x25 | 0x26 | 0xd0 => Number(Other),
        0x28..=0x3e => MemoryAccess,
        // memory.size, memory.grow: a memory (a zero byte, which reads as a number)
        0x3f | 0x40 => Number(Other),
        0x41 => Number(I32),
        0x42 => Number(I64),
        0x43 => Bytes(4, Float),
        0x44 => Bytes(8, Float),
        0xfc => Prefix,
        _ => Unknown,
    }
}

/// What follows the sub-opcode `sub` of the `0xFC` prefix.
const fn prefixed(sub: u64) -> Immediates {
    use Immediates::*;
    use Stream::*;
    match sub {
        // saturating truncations
        0..=7 => None,
        // data.drop, memory.fill, elem.drop, table.grow, table.size, table.fill (a memory is a
        // zero byte, which reads as a number)
        9 | 11 | 13 | 15..=17 => Number(Other),
        // memory.init, memory.copy, table.init, table.copy
        8 | 10 | 12 | 14 => Numbers(Other),
        _ => Unknown,
    }
}

static IMMEDIATES: [Immediates; 256] = {
    let mut table = [Immediates::Unknown; 256];
    let mut opcode = 0;
    while opcode < 256 {
        table[opcode] = immediates(opcode as u8);
        opcode += 1;
    }
    table
};

/// Moves one instruction: its opcode and immediates.
fn instruction(d: &mut impl Direction) -> Result<(), Error> {
    let at = d.at();
    let opcode = d.byte(Stream::Op)?;
    let unknown = |opcode| Err(Error::UnknownOpcode { opcode, at });
    let mut what = IMMEDIATES[usize::from(opcode)];
    if let Immediates::Prefix = what {
        let sub = leb(d, Stream::Op)?;
        what = prefixed(sub);
        if let Immediates::Unknown = what {
            return unknown(0xfc00 | u32::try_from(sub.min(0xff)).unwrap_or(0xff));
        }
    }
    match what {
        Immediates::None => {}
        Immediates::Number(stream) => {
            leb(d, stream)?;
        }
        Immediates::Numbers(stream) => {
            leb(d, stream)?;
            leb(d, stream)?;
        }
        Immediates::Bytes(n, stream) => {
            for _ in 0..n {
                d.byte(stream)?;
            }
        }
        Immediates::BranchTable => {
            for _ in 0..=leb(d, Stream::Branch)? {
                leb(d, Stream::Branch)?;
            }
        }
        Immediates::TypedSelect => {
            for _ in 0..leb(d, Stream::Other)? {
                leb(d, Stream::Other)?;
            }
        }
        Immediates::MemoryAccess => {
            // An alignment with bit 6 set would name a memory: multiple memories are not in the set.
            if leb(d, Stream::Op)? & 0x40 != 0 {
                return unknown(u32::from(opcode));
            }
            leb(d, Stream::MemoryOffset)?;
        }
        Immediates::Prefix | Immediates::Unknown => return unknown(u32::from(opcode)),
    }
    Ok(())
}

/// The walk's side that writes the module from the streams.
struct Joiner<'a> {
    streams: [&'a [u8]; STREAMS],
    out: &'a mut [u8],
    at: usize,
}

impl Direction for Joiner<'_> {
    fn byte(&mut self, stream: Stream) -> Result<u8, Error> {
        let from = self
            .streams
            .get_mut(stream as usize)
            .ok_or(Error::CutShort)?;
        let (&byte, rest) = from.split_first().ok_or(Error::CutShort)?;
        *from = rest;
        *self.out.get_mut(self.at).ok_or(Error::CutShort)? = byte;
        self.at += 1;
        Ok(byte)
    }
    fn at(&self) -> usize {
        self.at
    }
}

/// Writes into `out` the module whose split form is `split`; `out` must be as long as the
/// module. Every part must be used up exactly.
pub fn join(split: &[u8], out: &mut [u8]) -> Result<(), Error> {
    // Written without a call that can panic: the unpacker would carry the formatting of the
    // panic's message (twice its own size), though it never shows one.
    let mut lengths = split
        .get(..HEADER)
        .ok_or(Error::CutShort)?
        .chunks_exact(4)
        .map(|b| u32::from_le_bytes([b[0], b[1], b[2], b[3]]) as usize);
    let mut rest = split.get(HEADER..).ok_or(Error::CutShort)?;
    let mut next = || -> Result<&[u8], Error> {
        let length = lengths.next().ok_or(Error::Lengths)?;
        let (part, after) = rest.split_at_checked(length).ok_or(Error::Lengths)?;
        rest = after;
        Ok(part)
    };
    let prefix = next()?;
    let mut streams: [&[u8]; STREAMS] = [&[]; STREAMS];
    for stream in &mut streams {
        *stream = next()?;
    }
    let suffix = next()?;
    if !rest.is_empty() {
        return Err(Error::Lengths);
    }
    let code_end = out
        .len()
        .checked_sub(suffix.len())
        .filter(|&end| end >= prefix.len())
        .ok_or(Error::Lengths)?;
    let (code_out, suffix_out) = out.split_at_mut_checked(code_end).ok_or(Error::Lengths)?;
    suffix_out.copy_from_slice(suffix);
    let prefix_out = code_out.get_mut(..prefix.len()).ok_or(Error::Lengths)?;
    prefix_out.copy_from_slice(prefix);
    let mut joiner = Joiner {
        streams,
        out: code_out,
        at: prefix.len(),
    };
    code(&mut joiner, code_end)?;
    if joiner.streams.iter().any(|stream| !stream.is_empty()) {
        return Err(Error::Lengths);
    }
    Ok(())
}

#[cfg(not(target_arch = "wasm32"))]
pub use splitting::split;

#[cfg(not(target_arch = "wasm32"))]
mod splitting {
    use super::{code, Direction, Error, Stream, STREAMS};

    /// Reads a LEB128 number of at most 32 bits from `bytes` at `at`: its value and the next offset.
    fn read_u32(bytes: &[u8], mut at: usize) -> Result<(usize, usize), Error> {
        let mut value = 0usize;
        for shift in (0..32).step_by(7) {
            let byte = *bytes.get(at).ok_or(Error::Malformed { at })?;
            at += 1;
            value |= usize::from(byte & 0x7f) << shift;
            if byte & 0x80 == 0 {
                return Ok((value, at));
            }
        }
        Err(Error::Malformed { at })
    }

    /// Where the contents of the code section of `module` start and end.
    fn code_section(module: &[u8]) -> Result<(usize, usize), Error> {
        if module.get(..8) != Some(b"\0asm\x01\0\0\0".as_slice()) {
            return Err(Error::NotAModule);
        }
        let mut at = 8;
        while at < module.len() {
            let id = module[at];
            let (size, start) = read_u32(module, at + 1)?;
            let end = start
                .checked_add(size)
                .filter(|&end| end <= module.len())
                .ok_or(Error::Malformed { at })?;
            if id == 10 {
                return Ok((start, end));
            }
            at = end;
        }
        Err(Error::NotAModule)
    }

    /// The walk's side that reads the module into the streams.
    struct Splitter<'a> {
        module: &'a [u8],
        at: usize,
        streams: [Vec<u8>; STREAMS],
    }

    impl Direction for Splitter<'_> {
        fn byte(&mut self, stream: Stream) -> Result<u8, Error> {
            let byte = *self.module.get(self.at).ok_or(Error::CutShort)?;
            self.at += 1;
            self.streams[stream as usize].push(byte);
            Ok(byte)
        }
        fn at(&self) -> usize {
            self.at
        }
    }

    /// The split form of `module` (see the module's description).
    pub fn split(module: &[u8]) -> Result<Vec<u8>, Error> {
        let (start, end) = code_section(module)?;
        let mut splitter = Splitter {
            module: &module[..end],
            at: start,
            streams: Default::default(),
        };
        code(&mut splitter, end)?;
        let (prefix, suffix) = (&module[..start], &module[end..]);
        let parts: Vec<&[u8]> = [prefix]
            .into_iter()
            .chain(splitter.streams.iter().map(Vec::as_slice))
            .chain([suffix])
            .collect();
        let mut out = Vec::with_capacity(module.len() + super::HEADER);
        for part in &parts {
            let length = u32::try_from(part.len()).map_err(|_| Error::Lengths)?;
            out.extend_from_slice(&length.to_le_bytes());
        }
        for part in parts {
            out.extend_from_slice(part);
        }
        Ok(out)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A section: its id, its size and its contents.
    fn section(id: u8, contents: &[u8]) -> Vec<u8> {
        assert!(contents.len() < 128);
        [&[id, contents.len() as u8][..], contents].concat()
    }

    /// A module of two functions whose bodies hold an instruction of every kind of immediate,
    /// numbers of several lengths among them, with a custom section after the code.
    fn module() -> Vec<u8> {
        let first: &[u8] = &[
            0x02, // one group of locals:
            0x03, 0x7f, // 3 × i32
            0x01, 0x7e, // 1 × i64
            0x02, 0x40, // block
            0x03, 0x7f, // loop (result i32)
            0x41, 0xc0, 0xbb, 0x78, // i32.const −123456
            0x0d, 0x00, // br_if 0
            0x0b, // end
            0x0e, 0x02, 0x00, 0x01, 0x00, // br_table 0 1 0
            0x0b, // end
            0x20, 0x85, 0x01, // local.get 133
            0x21, 0x01, 0x22, 0x02, // local.set 1, local.tee 2
            0x23, 0x00, 0x24, 0x00, // global.get 0, global.set 0
            0x28, 0x02, 0x90, 0xce, 0x00, // i32.load align 2 offset 10000
            0x37, 0x03, 0x08, // i64.store align 3 offset 8
            0x42, 0xff, 0xff, 0xff, 0xff, 0x0f, // i64.const
            0x43, 1, 2, 3, 4, // f32.const
            0x44, 1, 2, 3, 4, 5, 6, 7, 8, // f64.const
            0x10, 0x01, // call 1
            0x11, 0x00, 0x00, // call_indirect type 0 table 0
            0x1c, 0x01, 0x7f, // select (i32)
            0x3f, 0x00, 0x40, 0x00, // memory.size, memory.grow
            0xd0, 0x70, 0xd1, 0xd2, 0x00, // ref.null func, ref.is_null, ref.func 0
            0x25, 0x00, 0x26, 0x00, // table.get 0, table.set 0
            0xfc, 0x00, // i32.trunc_sat_f32_s
            0xfc, 0x08, 0x00, 0x00, // memory.init 0
            0xfc, 0x09, 0x00, // data.drop 0
            0xfc, 0x0a, 0x00, 0x00, // memory.copy
            0xfc, 0x0b, 0x00, // memory.fill
            0xc0, 0x6a, 0x1a, 0x1b, // i32.extend8_s, i32.add, drop, select
            0x0b, // end
        ];
        let second: &[u8] = &[0x00, 0x01, 0x0f, 0x0b];
        let code = [
            &[0x02, first.len() as u8][..],
            first,
            &[second.len() as u8],
            second,
        ]
        .concat();
        [
            b"\0asm\x01\0\0\0".as_slice(),
            &section(1, &[0x01, 0x60, 0x00, 0x00]),
            &section(3, &[0x02, 0x00, 0x00]),
            &section(10, &code),
            &section(0, b"\x04namexyz"),
        ]
        .concat()
    }

    fn joined(split: &[u8], len: usize) -> Result<Vec<u8>, Error> {
        let mut out = vec![0; len];
        join(split, &mut out).map(|()| out)
    }

    #[test]
    fn join_gives_back_what_split_was_given() {
        let module = module();
        let split = split(&module).unwrap();
        assert_eq!(joined(&split, module.len()).unwrap(), module);
    }

    #[test]
    fn the_streams_hold_what_their_names_say() {
        let split = split(&module()).unwrap();
        let length = |i: usize| u32::from_le_bytes(split[4 * i..4 * i + 4].try_into().unwrap());
        let stream = |s: Stream| {
            let start = HEADER + (0..=s as usize).map(length).sum::<u32>() as usize;
            split[start..start + length(s as usize + 1) as usize].to_vec()
        };
        assert_eq!(stream(Stream::Local), [0x85, 0x01, 0x01, 0x02]);
        assert_eq!(stream(Stream::I32), [0xc0, 0xbb, 0x78]);
        assert_eq!(stream(Stream::MemoryOffset), [0x90, 0xce, 0x00, 0x08]);
        assert_eq!(stream(Stream::Function), [0x01, 0x00]);
        assert_eq!(stream(Stream::Branch), [0x00, 0x02, 0x00, 0x01, 0x00]);
        assert_eq!(stream(Stream::BlockType), [0x40, 0x7f]);
        assert_eq!(stream(Stream::BodySize).len(), 2);
        assert_eq!(stream(Stream::Float).len(), 12);
    }

    #[test]
    fn an_opcode_outside_the_set_fails_the_split() {
        let mut module = module();
        // The second body's `return` becomes a SIMD prefix.
        let at = module
            .windows(4)
            .position(|w| w == [0x00, 0x01, 0x0f, 0x0b])
            .unwrap()
            + 2;
        module[at] = 0xfd;
        assert_eq!(
            split(&module),
            Err(Error::UnknownOpcode { opcode: 0xfd, at })
        );
    }

    #[test]
    fn a_module_without_code_or_magic_fails_the_split() {
        assert_eq!(split(b"\0asm\x01\0\0\0"), Err(Error::NotAModule));
        assert_eq!(split(b"hello, world"), Err(Error::NotAModule));
    }

    #[test]
    fn broken_split_forms_fail_the_join() {
        let module = module();
        let split = split(&module).unwrap();
        assert_eq!(
            joined(&split[..split.len() - 1], module.len()),
            Err(Error::Lengths)
        );
        assert_eq!(joined(&split[..10], module.len()), Err(Error::CutShort));
        assert!(joined(&split, module.len() - 1).is_err());
        assert!(joined(&split, module.len() + 1).is_err());
        // One opcode byte fewer: the lengths no longer add up.
        let mut short = split.clone();
        let op_length = u32::from_le_bytes(short[4..8].try_into().unwrap());
        short[4..8].copy_from_slice(&(op_length - 1).to_le_bytes());
        assert!(joined(&short, module.len()).is_err());
    }
}
