//! The decoder the targets read their choices from.
//!
//! In: the fuzz input. Out: bytes, integers, picks from tables and "interesting" floats. Reading past
//! the end yields zeros, so every input decodes and a shorter input is a prefix of the same run.

/// Float values that find edge cases: zeros, ones, halves, the extremes, infinities and NaN.
const FLOATS: [f32; 16] = [
    0.0,
    1.0,
    -1.0,
    0.5,
    2.0,
    -0.0,
    0.25,
    1e-30,
    1e30,
    -1e30,
    f32::MAX,
    f32::MIN,
    f32::INFINITY,
    f32::NEG_INFINITY,
    f32::NAN,
    255.0,
];

/// Integers at the edges of the i32 range and of luz's limits.
const INTS: [i32; 12] = [
    -1,
    i32::MIN,
    i32::MAX,
    i32::MAX - 1,
    1 << 16,
    1 << 20,
    65535,
    4096,
    -65536,
    1 << 30,
    257,
    2048,
];

pub struct Input<'a> {
    data: &'a [u8],
    pos: usize,
}

impl<'a> Input<'a> {
    pub fn new(data: &'a [u8]) -> Input<'a> {
        Input { data, pos: 0 }
    }

    pub fn is_empty(&self) -> bool {
        self.pos >= self.data.len()
    }

    pub fn byte(&mut self) -> u8 {
        let b = self.data.get(self.pos).copied().unwrap_or(0);
        self.pos = self.pos.saturating_add(1);
        b
    }

    pub fn bool(&mut self) -> bool {
        self.byte() & 1 != 0
    }

    pub fn u16(&mut self) -> u16 {
        u16::from_le_bytes([self.byte(), self.byte()])
    }

    pub fn u32(&mut self) -> u32 {
        u32::from_le_bytes([self.byte(), self.byte(), self.byte(), self.byte()])
    }

    /// One of `table`, chosen by the next byte.
    pub fn pick<T: Copy>(&mut self, table: &[T]) -> T {
        table[self.byte() as usize % table.len()]
    }

    /// A small count below `n` most of the time, an edge integer sometimes (the caller bounds the
    /// work such a value can cause).
    pub fn int(&mut self, n: u8) -> i32 {
        let b = self.byte();
        match b {
            0..=223 => (b % n.max(1)) as i32,
            224..=239 => self.pick(&INTS),
            _ => -((b & 7) as i32) - 1,
        }
    }

    /// A count in `0..n`, never an edge value.
    pub fn small(&mut self, n: u8) -> i32 {
        (self.byte() % n.max(1)) as i32
    }

    /// An interesting float most of the time, any bit pattern or a small multiple of 1/8 otherwise.
    pub fn f32(&mut self) -> f32 {
        let b = self.byte();
        match b {
            0..=127 => FLOATS[b as usize % FLOATS.len()],
            128..=191 => f32::from_bits(self.u32()),
            _ => (b as i32 - 224) as f32 / 8.0,
        }
    }

    /// A float in a range that draws on a small framebuffer (coordinates, colours).
    pub fn coord(&mut self) -> f32 {
        let b = self.byte();
        if b >= 248 {
            return FLOATS[b as usize % FLOATS.len()];
        }
        (b as f32 - 124.0) / 100.0
    }

    /// The bytes not read yet.
    pub fn rest(&self) -> &'a [u8] {
        self.data.get(self.pos..).unwrap_or(&[])
    }

    /// `n` bytes: the unread input repeated (zeros if none is left), so a buffer of any size the
    /// parameters ask for costs no input.
    pub fn fill(&self, n: usize) -> Vec<u8> {
        let src = self.rest();
        if src.is_empty() {
            return vec![0; n];
        }
        src.iter().copied().cycle().take(n).collect()
    }
}
