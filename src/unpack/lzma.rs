//! The decoder of the LZMA "alone" format (`xz --format=lzma`), compiled to a wasm module of
//! its own. The release build ships the app's wasm packed this way, a fifth smaller than gzip
//! makes it (tools/post-build.mjs), and `unpack.js` unpacks it with this module before the app
//! starts: compiled code, because a decoder in JavaScript spends most of a first visit warming
//! up. Written from the format's description (Igor Pavlov's LZMA specification). The whole
//! output is kept, so it is its own dictionary; there is one decoder, its state a static.
//!
//! The calls, in order: [`prepare`] (room for the packed and the unpacked bytes; the caller
//! copies the packed ones in), [`start`], then [`decode_to`] until it returns the whole length;
//! for the app's wasm, whose unpacked bytes are its split form, then [`join`].

use core::arch::wasm32;
use core::ptr::addr_of_mut;

/// Where each group of adaptive probabilities starts in the one table of them.
const IS_MATCH: usize = 0; // 12 states × 16 position states
const IS_REP: usize = 192; // 12 states each
const IS_REP_G0: usize = 204;
const IS_REP_G1: usize = 216;
const IS_REP_G2: usize = 228;
const IS_REP0_LONG: usize = 240; // 12 × 16
const POS_SLOT: usize = 432; // 4 length states × 64
const SPEC_POS: usize = 688; // 115 for the distances of slots 4 … 13
const ALIGN: usize = 803; // 16
/// A length coder: two choices, 16 × 8 low, 16 × 8 middle and 256 high lengths.
const MATCH_LENGTH: usize = 819;
const REP_LENGTH: usize = MATCH_LENGTH + 514;
const LITERAL: usize = REP_LENGTH + 514; // 0x300 per literal context
const CHOICE: usize = 0;
const CHOICE_2: usize = 1;
const LOW: usize = 2;
const MID: usize = 130;
const HIGH: usize = 258;
/// lc + lp ≤ 4, as xz allows: at most 16 literal contexts.
const PROBS: usize = LITERAL + (0x300 << 4);

const TOP: u32 = 1 << 24;
const HEADER: usize = 13;

/// What went wrong, as the negative results of [`start`] and [`decode_to`].
#[repr(i32)]
enum Failure {
    Properties = -1,
    StartByte = -2,
    Size = -3,
    Data = -4,
    EndedEarly = -5,
    CutShort = -6,
    NotStarted = -7,
    /// The unpacked bytes are not the split form of a module of the size asked for.
    Streams = -8,
}

struct State {
    probs: [u16; PROBS],
    packed_len: usize,
    out_len: usize,
    joined_len: usize,
    started: bool,
    at: usize,
    range: u32,
    code: u32,
    lc: u32,
    lp_mask: usize,
    pb_mask: usize,
    pos: usize,
    state: usize,
    reps: [usize; 4],
}

static mut STATE: State = State {
    probs: [0; PROBS],
    packed_len: 0,
    out_len: 0,
    joined_len: 0,
    started: false,
    at: 0,
    range: 0,
    code: 0,
    lc: 0,
    lp_mask: 0,
    pb_mask: 0,
    pos: 0,
    state: 0,
    reps: [0; 4],
};

extern "C" {
    /// The end of the module's own memory (set by the linker).
    static __heap_base: u8;
}

fn buffers_start() -> usize {
    core::ptr::addr_of!(__heap_base) as usize
}

fn state() -> &'static mut State {
    // SAFETY: wasm runs one thread here, and each exported call takes this reference once.
    unsafe { &mut *addr_of_mut!(STATE) }
}

/// Makes room for `packed_len` packed bytes, `out_len` unpacked ones and the `joined_len` bytes
/// of the module they are the split form of (0 for bytes that are not), in that order, and
/// returns where the packed ones go (0 if the memory cannot grow).
#[no_mangle]
pub extern "C" fn prepare(packed_len: usize, out_len: usize, joined_len: usize) -> usize {
    let start = buffers_start();
    let Some(end) = start
        .checked_add(packed_len)
        .and_then(|e| e.checked_add(out_len))
        .and_then(|e| e.checked_add(joined_len))
    else {
        return 0;
    };
    let pages = end.div_ceil(65536);
    let have = wasm32::memory_size(0);
    if pages > have && wasm32::memory_grow(0, pages - have) == usize::MAX {
        return 0;
    }
    let s = state();
    s.packed_len = packed_len;
    s.out_len = out_len;
    s.joined_len = joined_len;
    s.started = false;
    start
}

/// Reads the header of the packed bytes and readies the decoder; 0, or a [`Failure`].
#[no_mangle]
pub extern "C" fn start() -> i32 {
    let s = state();
    let (packed, _) = buffers(s);
    if packed.len() < HEADER + 5 {
        return Failure::CutShort as i32;
    }
    let props = u32::from(packed[0]);
    let (lc, lp, pb) = (props % 9, props / 9 % 5, props / 45);
    if props >= 225 || lc + lp > 4 {
        return Failure::Properties as i32;
    }
    let mut recorded = [0u8; 8];
    recorded.copy_from_slice(&packed[5..HEADER]);
    let recorded = u64::from_le_bytes(recorded);
    // xz records "unknown" (all ones) and ends the stream with a marker instead.
    if recorded != u64::MAX && recorded != s.out_len as u64 {
        return Failure::Size as i32;
    }
    if packed[HEADER] != 0 {
        return Failure::StartByte as i32;
    }
    let mut code = [0u8; 4];
    code.copy_from_slice(&packed[HEADER + 1..HEADER + 5]);
    s.code = u32::from_be_bytes(code);
    s.range = u32::MAX;
    s.at = HEADER + 5;
    s.probs.fill(1024);
    s.lc = lc;
    s.lp_mask = (1 << lp) - 1;
    s.pb_mask = (1 << pb) - 1;
    s.pos = 0;
    s.state = 0;
    s.reps = [0; 4];
    s.started = true;
    0
}

/// Decodes at least up to `limit` bytes of the output (a match may run on beyond it) or to its
/// end; returns how many bytes are decoded, or a [`Failure`].
#[no_mangle]
pub extern "C" fn decode_to(limit: usize) -> i32 {
    let s = state();
    if !s.started {
        return Failure::NotStarted as i32;
    }
    let (packed, out) = buffers(s);
    let mut run = Run { s, packed, out };
    match run.decode_to(limit) {
        Ok(pos) => pos as i32,
        // Reading past the end gives zeros, which soon decode to nonsense.
        Err(_) if run.s.at > run.packed.len() => Failure::CutShort as i32,
        Err(failure) => failure as i32,
    }
}

/// Writes the module whose split form the whole output is (`crate::code_streams`) after it;
/// returns its length, or a [`Failure`].
#[no_mangle]
pub extern "C" fn join() -> i32 {
    let s = state();
    if !s.started || s.pos != s.out_len {
        return Failure::NotStarted as i32;
    }
    let (split, joined) = unpacked_and_joined(s);
    match crate::code_streams::join(split, joined) {
        Ok(()) => joined.len() as i32,
        Err(_) => Failure::Streams as i32,
    }
}

fn buffers(s: &State) -> (&'static [u8], &'static mut [u8]) {
    let start = buffers_start();
    // SAFETY: `prepare` grew the memory to hold the three buffers, and nothing else uses it.
    unsafe {
        (
            core::slice::from_raw_parts(start as *const u8, s.packed_len),
            core::slice::from_raw_parts_mut((start + s.packed_len) as *mut u8, s.out_len),
        )
    }
}

fn unpacked_and_joined(s: &State) -> (&'static [u8], &'static mut [u8]) {
    let start = buffers_start() + s.packed_len;
    // SAFETY: as in `buffers`; the joined bytes follow the unpacked ones.
    unsafe {
        (
            core::slice::from_raw_parts(start as *const u8, s.out_len),
            core::slice::from_raw_parts_mut((start + s.out_len) as *mut u8, s.joined_len),
        )
    }
}

struct Run<'a> {
    s: &'a mut State,
    packed: &'a [u8],
    out: &'a mut [u8],
}

impl Run<'_> {
    #[inline(always)]
    fn normalize(&mut self) {
        if self.s.range < TOP {
            // Past the end reads zeros; `decode_to` then reports the stream as cut short.
            let byte = self.packed.get(self.s.at).copied().unwrap_or(0);
            self.s.at += 1;
            self.s.range <<= 8;
            self.s.code = (self.s.code << 8) | u32::from(byte);
        }
    }

    /// One bit coded with the adaptive probability `i`.
    #[inline(always)]
    fn bit(&mut self, i: usize) -> usize {
        let prob = u32::from(self.s.probs[i]);
        let bound = (self.s.range >> 11) * prob;
        let b = if self.s.code < bound {
            self.s.range = bound;
            self.s.probs[i] = (prob + ((2048 - prob) >> 5)) as u16;
            0
        } else {
            self.s.range -= bound;
            self.s.code -= bound;
            self.s.probs[i] = (prob - (prob >> 5)) as u16;
            1
        };
        self.normalize();
        b
    }

    /// Walks the bit tree at `base` from node `m` down to a leaf (a node ≥ `leaves`).
    #[inline(always)]
    fn climb(&mut self, base: usize, mut m: usize, leaves: usize) -> usize {
        while m < leaves {
            m = (m << 1) | self.bit(base + m);
        }
        m
    }

    /// A `bits`-bit number coded high bit first with the bit tree at `base`.
    fn tree(&mut self, base: usize, bits: u32) -> usize {
        self.climb(base, 1, 1 << bits) - (1 << bits)
    }

    /// A `bits`-bit number coded low bit first with the bit tree at `base`.
    fn reverse_tree(&mut self, base: usize, bits: u32) -> usize {
        let mut m = 1;
        let mut symbol = 0;
        for i in 0..bits {
            let b = self.bit(base + m);
            m = (m << 1) | b;
            symbol |= b << i;
        }
        symbol
    }

    /// `bits` bits of probability one half.
    fn direct(&mut self, bits: u32) -> usize {
        let mut result = 0;
        for _ in 0..bits {
            self.s.range >>= 1;
            let b = if self.s.code >= self.s.range {
                self.s.code -= self.s.range;
                1
            } else {
                0
            };
            result = (result << 1) | b;
            self.normalize();
        }
        result
    }

    /// A match length less 2, from the length coder at `base`.
    fn length(&mut self, base: usize, pos_state: usize) -> usize {
        if self.bit(base + CHOICE) == 0 {
            self.tree(base + LOW + (pos_state << 3), 3)
        } else if self.bit(base + CHOICE_2) == 0 {
            8 + self.tree(base + MID + (pos_state << 3), 3)
        } else {
            16 + self.tree(base + HIGH, 8)
        }
    }

    fn literal(&mut self, pos: usize, state: usize, rep0: usize) -> Result<u8, Failure> {
        let previous = if pos > 0 {
            usize::from(self.out[pos - 1])
        } else {
            0
        };
        let context = ((pos & self.s.lp_mask) << self.s.lc) + (previous >> (8 - self.s.lc));
        let base = LITERAL + 0x300 * context;
        let mut symbol = 1;
        if state >= 7 {
            // After a match the literal is coded against the byte the match would have copied.
            let mut match_byte = usize::from(*self.before(pos, rep0)?);
            while symbol < 0x100 {
                let match_bit = (match_byte >> 7) & 1;
                match_byte <<= 1;
                let b = self.bit(base + ((1 + match_bit) << 8) + symbol);
                symbol = (symbol << 1) | b;
                if match_bit != b {
                    break;
                }
            }
        }
        Ok(self.climb(base, symbol, 0x100) as u8)
    }

    /// The byte `distance + 1` before `pos`.
    fn before(&self, pos: usize, distance: usize) -> Result<&u8, Failure> {
        pos.checked_sub(distance + 1)
            .map(|from| &self.out[from])
            .ok_or(Failure::Data)
    }

    /// The distance less 1 of a new match of `len` (less 2); `None` for the end marker.
    fn distance(&mut self, len: usize) -> Option<usize> {
        let slot = self.tree(POS_SLOT + (len.min(3) << 6), 6);
        if slot < 4 {
            return Some(slot);
        }
        let bits = (slot as u32 >> 1) - 1;
        let base = (2 | (slot & 1)) << bits;
        let distance = if slot < 14 {
            base + self.reverse_tree(SPEC_POS + base - slot, bits)
        } else {
            base + (self.direct(bits - 4) << 4) + self.reverse_tree(ALIGN, 4)
        };
        (distance != u32::MAX as usize).then_some(distance)
    }

    fn decode_to(&mut self, limit: usize) -> Result<usize, Failure> {
        let size = self.out.len();
        let limit = limit.min(size);
        let [mut rep0, mut rep1, mut rep2, mut rep3] = self.s.reps;
        let mut state = self.s.state;
        let mut pos = self.s.pos;
        let mut ended = false;
        while pos < limit {
            let pos_state = pos & self.s.pb_mask;
            if self.bit(IS_MATCH + ((state << 4) | pos_state)) == 0 {
                self.out[pos] = self.literal(pos, state, rep0)?;
                pos += 1;
                state = match state {
                    0..4 => 0,
                    4..10 => state - 3,
                    _ => state - 6,
                };
                continue;
            }
            let len;
            if self.bit(IS_REP + state) == 0 {
                len = self.length(MATCH_LENGTH, pos_state);
                let Some(distance) = self.distance(len) else {
                    ended = true;
                    break;
                };
                (rep3, rep2, rep1, rep0) = (rep2, rep1, rep0, distance);
                state = if state < 7 { 7 } else { 10 };
            } else {
                if pos == 0 {
                    return Err(Failure::Data);
                }
                if self.bit(IS_REP_G0 + state) == 0 {
                    if self.bit(IS_REP0_LONG + ((state << 4) | pos_state)) == 0 {
                        // A single byte from the last distance.
                        self.out[pos] = *self.before(pos, rep0)?;
                        pos += 1;
                        state = if state < 7 { 9 } else { 11 };
                        continue;
                    }
                } else {
                    let distance;
                    if self.bit(IS_REP_G1 + state) == 0 {
                        distance = rep1;
                    } else {
                        if self.bit(IS_REP_G2 + state) == 0 {
                            distance = rep2;
                        } else {
                            distance = rep3;
                            rep3 = rep2;
                        }
                        rep2 = rep1;
                    }
                    rep1 = rep0;
                    rep0 = distance;
                }
                len = self.length(REP_LENGTH, pos_state);
                state = if state < 7 { 8 } else { 11 };
            }
            let from = pos.checked_sub(rep0 + 1).ok_or(Failure::Data)?;
            let end = (pos + len + 2).min(size);
            // Byte by byte: a match may overlap the bytes it writes.
            for i in 0..end - pos {
                self.out[pos + i] = self.out[from + i];
            }
            pos = end;
        }
        if self.s.at > self.packed.len() {
            return Err(Failure::CutShort);
        }
        if if ended { pos != size } else { pos < limit } {
            return Err(Failure::EndedEarly);
        }
        self.s.pos = pos;
        self.s.state = state;
        self.s.reps = [rep0, rep1, rep2, rep3];
        Ok(pos)
    }
}
