//! NumPy `.npy` version 1.0 files (the format `numpy.load` reads with no options): a magic
//! string, a Python-dict header padded to 64 bytes, then the C-order data.
use std::io::{self, Write};

/// An element type this writer supports.
pub trait Element: Copy {
    /// NumPy's `descr` for it (little-endian).
    const DESCR: &'static str;
    /// Appends its little-endian bytes.
    fn put(self, out: &mut Vec<u8>);
}

impl Element for u8 {
    const DESCR: &'static str = "|u1";
    fn put(self, out: &mut Vec<u8>) {
        out.push(self);
    }
}

impl Element for i32 {
    const DESCR: &'static str = "<i4";
    fn put(self, out: &mut Vec<u8>) {
        out.extend_from_slice(&self.to_le_bytes());
    }
}

impl Element for f32 {
    const DESCR: &'static str = "<f4";
    fn put(self, out: &mut Vec<u8>) {
        out.extend_from_slice(&self.to_le_bytes());
    }
}

/// The header for an array of `shape` (C order).
pub fn header<T: Element>(shape: &[usize]) -> Vec<u8> {
    let dims: Vec<String> = shape.iter().map(usize::to_string).collect();
    let tuple = if dims.len() == 1 {
        format!("({},)", dims[0])
    } else {
        format!("({})", dims.join(", "))
    };
    let mut dict = format!(
        "{{'descr': '{}', 'fortran_order': False, 'shape': {}, }}",
        T::DESCR,
        tuple
    );
    // Magic (6) + version (2) + length (2) + dict + '\n' is a multiple of 64.
    let unpadded = 10 + dict.len() + 1;
    dict.push_str(&" ".repeat(unpadded.next_multiple_of(64) - unpadded));
    dict.push('\n');
    let mut out = b"\x93NUMPY\x01\x00".to_vec();
    out.extend_from_slice(&(dict.len() as u16).to_le_bytes());
    out.extend_from_slice(dict.as_bytes());
    out
}

/// Writes `data` (C order) as an array of `shape`; the lengths must agree.
///
/// ```
/// let mut buf = Vec::new();
/// cnrrt_dataset::npy::write(&mut buf, &[2, 3], &[1u8, 2, 3, 4, 5, 6]).unwrap();
/// assert_eq!(&buf[..6], b"\x93NUMPY");
/// assert_eq!(buf.len() % 64, 6); // 64-byte header, then 6 bytes
/// ```
pub fn write<T: Element>(out: &mut impl Write, shape: &[usize], data: &[T]) -> io::Result<()> {
    let n: usize = shape.iter().product();
    if n != data.len() {
        return Err(io::Error::new(
            io::ErrorKind::InvalidInput,
            format!("npy shape {shape:?} holds {n} values, got {}", data.len()),
        ));
    }
    out.write_all(&header::<T>(shape))?;
    let mut bytes = Vec::with_capacity(n * std::mem::size_of::<T>());
    for &v in data {
        v.put(&mut bytes);
    }
    out.write_all(&bytes)
}

/// Packs 0/1 values 8 to a byte along the last axis, most significant bit first
/// (`numpy.packbits(a, axis=-1)`; `numpy.unpackbits(b, axis=-1, count=width)` undoes it).
///
/// ```
/// assert_eq!(cnrrt_dataset::npy::pack_rows(&[1, 0, 0, 0, 0, 0, 0, 1, 1], 9), vec![0b1000_0001, 0b1000_0000]);
/// ```
pub fn pack_rows(bits: &[u8], width: usize) -> Vec<u8> {
    let per_row = width.div_ceil(8);
    let mut out = Vec::with_capacity(bits.len() / width.max(1) * per_row);
    for row in bits.chunks(width) {
        let mut packed = vec![0u8; per_row];
        for (i, &b) in row.iter().enumerate() {
            if b != 0 {
                packed[i / 8] |= 0x80 >> (i % 8);
            }
        }
        out.extend_from_slice(&packed);
    }
    out
}
