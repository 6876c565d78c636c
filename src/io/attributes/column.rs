//! Typed value columns: PLY's eight scalar types, stored as declared.

/// The eight PLY scalar types.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Scalar {
    /// `char` / `int8`.
    I8,
    /// `uchar` / `uint8`.
    U8,
    /// `short` / `int16`.
    I16,
    /// `ushort` / `uint16`.
    U16,
    /// `int` / `int32`.
    I32,
    /// `uint` / `uint32`.
    U32,
    /// `float` / `float32`.
    F32,
    /// `double` / `float64`.
    F64,
}

impl Scalar {
    /// Every type, smallest first.
    pub const ALL: [Scalar; 8] = [
        Scalar::I8,
        Scalar::U8,
        Scalar::I16,
        Scalar::U16,
        Scalar::I32,
        Scalar::U32,
        Scalar::F32,
        Scalar::F64,
    ];

    /// Bytes per value.
    pub fn size(self) -> usize {
        match self {
            Scalar::I8 | Scalar::U8 => 1,
            Scalar::I16 | Scalar::U16 => 2,
            Scalar::I32 | Scalar::U32 | Scalar::F32 => 4,
            Scalar::F64 => 8,
        }
    }

    /// Whether the type is a floating-point one.
    pub fn is_float(self) -> bool {
        matches!(self, Scalar::F32 | Scalar::F64)
    }

    /// The classic name (`uchar`) and the sized alias (`uint8`).
    pub fn names(self) -> (&'static str, &'static str) {
        match self {
            Scalar::I8 => ("char", "int8"),
            Scalar::U8 => ("uchar", "uint8"),
            Scalar::I16 => ("short", "int16"),
            Scalar::U16 => ("ushort", "uint16"),
            Scalar::I32 => ("int", "int32"),
            Scalar::U32 => ("uint", "uint32"),
            Scalar::F32 => ("float", "float32"),
            Scalar::F64 => ("double", "float64"),
        }
    }

    /// Smallest and largest value, for range checks of text and casts.
    pub(crate) fn int_range(self) -> (i64, i64) {
        match self {
            Scalar::I8 => (i8::MIN as i64, i8::MAX as i64),
            Scalar::U8 => (0, u8::MAX as i64),
            Scalar::I16 => (i16::MIN as i64, i16::MAX as i64),
            Scalar::U16 => (0, u16::MAX as i64),
            Scalar::I32 => (i32::MIN as i64, i32::MAX as i64),
            Scalar::U32 => (0, u32::MAX as i64),
            Scalar::F32 | Scalar::F64 => (i64::MIN, i64::MAX),
        }
    }
}

/// A declared type as spelled in the header, so it is written back the same way.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct TypeName {
    /// The scalar type.
    pub scalar: Scalar,
    /// Spelled `int8` … `float64` rather than `char` … `double`.
    pub alias: bool,
}

impl TypeName {
    /// The type under its classic name (`uchar`, not `uint8`).
    pub const fn new(scalar: Scalar) -> Self {
        Self {
            scalar,
            alias: false,
        }
    }

    /// The type a header spells `name` (classic or alias); `None` for no PLY type.
    pub fn parse(name: &str) -> Option<Self> {
        Scalar::ALL.into_iter().find_map(|s| {
            let (classic, alias) = s.names();
            if name == classic {
                Some(Self {
                    scalar: s,
                    alias: false,
                })
            } else if name == alias {
                Some(Self {
                    scalar: s,
                    alias: true,
                })
            } else {
                None
            }
        })
    }

    /// The name as the header spelled it.
    pub fn as_str(self) -> &'static str {
        let (classic, alias) = self.scalar.names();
        if self.alias {
            alias
        } else {
            classic
        }
    }
}

/// A `float` value as a text format writes it: the f64 of the f32's
/// shortest digits (an OBJ `vn` written from it reads back as exactly
/// that); any other type's value as it is.
pub(crate) fn as_written(v: f64, s: Scalar) -> f64 {
    if s != Scalar::F32 {
        return v;
    }
    let mut buffer = ryu::Buffer::new();
    buffer.format(v as f32).parse().unwrap_or(v)
}

/// Values of one scalar type.
#[derive(Clone, Debug, PartialEq)]
pub enum Column {
    /// `char` values.
    I8(Vec<i8>),
    /// `uchar` values.
    U8(Vec<u8>),
    /// `short` values.
    I16(Vec<i16>),
    /// `ushort` values.
    U16(Vec<u16>),
    /// `int` values.
    I32(Vec<i32>),
    /// `uint` values.
    U32(Vec<u32>),
    /// `float` values.
    F32(Vec<f32>),
    /// `double` values.
    F64(Vec<f64>),
}

/// Runs `$body` with `$v` bound to the column's vector, whatever its type.
macro_rules! each_column {
    ($col:expr, $v:ident => $body:expr) => {
        match $col {
            Column::I8($v) => $body,
            Column::U8($v) => $body,
            Column::I16($v) => $body,
            Column::U16($v) => $body,
            Column::I32($v) => $body,
            Column::U32($v) => $body,
            Column::F32($v) => $body,
            Column::F64($v) => $body,
        }
    };
}
pub(crate) use each_column;

impl Column {
    /// An empty column of `scalar`, with room for `n` values.
    pub fn with_capacity(scalar: Scalar, n: usize) -> Self {
        match scalar {
            Scalar::I8 => Column::I8(Vec::with_capacity(n)),
            Scalar::U8 => Column::U8(Vec::with_capacity(n)),
            Scalar::I16 => Column::I16(Vec::with_capacity(n)),
            Scalar::U16 => Column::U16(Vec::with_capacity(n)),
            Scalar::I32 => Column::I32(Vec::with_capacity(n)),
            Scalar::U32 => Column::U32(Vec::with_capacity(n)),
            Scalar::F32 => Column::F32(Vec::with_capacity(n)),
            Scalar::F64 => Column::F64(Vec::with_capacity(n)),
        }
    }

    /// The column's scalar type.
    pub fn scalar(&self) -> Scalar {
        match self {
            Column::I8(_) => Scalar::I8,
            Column::U8(_) => Scalar::U8,
            Column::I16(_) => Scalar::I16,
            Column::U16(_) => Scalar::U16,
            Column::I32(_) => Scalar::I32,
            Column::U32(_) => Scalar::U32,
            Column::F32(_) => Scalar::F32,
            Column::F64(_) => Scalar::F64,
        }
    }

    /// Values held.
    pub fn len(&self) -> usize {
        each_column!(self, v => v.len())
    }

    /// Whether it holds no value.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Value `i` widened to f64 (exact for every type).
    pub fn get_f64(&self, i: usize) -> f64 {
        match self {
            Column::I8(v) => f64::from(v[i]),
            Column::U8(v) => f64::from(v[i]),
            Column::I16(v) => f64::from(v[i]),
            Column::U16(v) => f64::from(v[i]),
            Column::I32(v) => f64::from(v[i]),
            Column::U32(v) => f64::from(v[i]),
            Column::F32(v) => f64::from(v[i]),
            Column::F64(v) => v[i],
        }
    }

    /// Appends `x` converted with `as` semantics (saturating for integers).
    pub fn push_f64(&mut self, x: f64) {
        match self {
            Column::I8(v) => v.push(x as i8),
            Column::U8(v) => v.push(x as u8),
            Column::I16(v) => v.push(x as i16),
            Column::U16(v) => v.push(x as u16),
            Column::I32(v) => v.push(x as i32),
            Column::U32(v) => v.push(x as u32),
            Column::F32(v) => v.push(x as f32),
            Column::F64(v) => v.push(x),
        }
    }

    /// A new column holding `self[i]` for each `i` of `picks`.
    pub fn gather(&self, picks: impl Iterator<Item = usize>) -> Column {
        match self {
            Column::I8(v) => Column::I8(picks.map(|i| v[i]).collect()),
            Column::U8(v) => Column::U8(picks.map(|i| v[i]).collect()),
            Column::I16(v) => Column::I16(picks.map(|i| v[i]).collect()),
            Column::U16(v) => Column::U16(picks.map(|i| v[i]).collect()),
            Column::I32(v) => Column::I32(picks.map(|i| v[i]).collect()),
            Column::U32(v) => Column::U32(picks.map(|i| v[i]).collect()),
            Column::F32(v) => Column::F32(picks.map(|i| v[i]).collect()),
            Column::F64(v) => Column::F64(picks.map(|i| v[i]).collect()),
        }
    }

    /// Bit-level equality (NaN equals itself), for round-trip checks.
    pub fn same_bits(&self, other: &Column) -> bool {
        match (self, other) {
            (Column::F32(a), Column::F32(b)) => a
                .iter()
                .map(|x| x.to_bits())
                .eq(b.iter().map(|x| x.to_bits())),
            (Column::F64(a), Column::F64(b)) => a
                .iter()
                .map(|x| x.to_bits())
                .eq(b.iter().map(|x| x.to_bits())),
            (a, b) => a == b,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_name_and_alias_parses_back() {
        for s in Scalar::ALL {
            let (classic, alias) = s.names();
            assert_eq!(
                TypeName::parse(classic),
                Some(TypeName {
                    scalar: s,
                    alias: false
                })
            );
            assert_eq!(
                TypeName::parse(alias),
                Some(TypeName {
                    scalar: s,
                    alias: true
                })
            );
            assert_eq!(TypeName::parse(alias).unwrap().as_str(), alias);
        }
        assert_eq!(TypeName::parse("int64"), None);
    }

    #[test]
    fn push_saturates_and_gather_picks() {
        let mut c = Column::with_capacity(Scalar::U8, 2);
        c.push_f64(300.0);
        c.push_f64(-1.0);
        assert_eq!(c, Column::U8(vec![255, 0]));
        assert_eq!(c.gather([1, 1, 0].into_iter()), Column::U8(vec![0, 0, 255]));
    }
}
