//! Picking named fields out of a result without building its whole JSON tree: a serde
//! serializer that walks only the branches leading to the requested paths and renders the value
//! found at each path as JSON (`wheelsets.0.lateral_m` → a number). A sweep's output columns
//! are such paths.

use serde::ser::{self, Impossible, Serialize};
use serde_json::Value;

/// A dotted field path split into its segments (`wheelsets.0.lateral_m`), each with the index it
/// spells if it is one.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct FieldPath(Vec<(String, Option<usize>)>);

impl FieldPath {
    /// Splits a dotted path; `None` for an empty path or segment.
    pub fn parse(path: &str) -> Option<Self> {
        let parts: Vec<(String, Option<usize>)> = path
            .split('.')
            .map(|s| {
                let index = (!s.starts_with('+')).then(|| s.parse().ok()).flatten();
                (s.to_string(), index)
            })
            .collect();
        (!parts.iter().any(|p| p.0.is_empty())).then_some(Self(parts))
    }
}

/// The most fields [`pick`] takes at once.
pub const MAX_FIELDS: usize = 128;

/// A step of the walk: a field name, an element index, or a map key — kept without allocating
/// for the first two (the walk runs once per sweep case).
#[derive(Debug, Clone)]
enum Step {
    Name(&'static str),
    Index(usize),
    Key(String),
}

impl Step {
    fn is(&self, segment: &(String, Option<usize>)) -> bool {
        match self {
            Self::Name(n) => *n == segment.0,
            Self::Key(k) => *k == segment.0,
            Self::Index(i) => segment.1 == Some(*i),
        }
    }
}

/// The value at each path of `fields` in `value` as JSON (`None`: no such field). At most
/// [`MAX_FIELDS`] fields are looked for.
pub fn pick<T: Serialize + ?Sized>(value: &T, fields: &[FieldPath]) -> Vec<Option<Value>> {
    let mut out = vec![None; fields.len()];
    let n = fields.len().min(MAX_FIELDS);
    let mut walker = Walker {
        fields: &fields[..n],
        out: &mut out,
        depth: 0,
        active: if n == MAX_FIELDS {
            u128::MAX
        } else {
            (1u128 << n) - 1
        },
    };
    // A result type whose serialisation fails has no fields to give.
    let _ = value.serialize(&mut walker);
    out
}

struct Walker<'a> {
    fields: &'a [FieldPath],
    out: &'a mut [Option<Value>],
    /// Segments of the current path.
    depth: usize,
    /// The fields whose path starts with the current one (bit i: field i).
    active: u128,
}

/// The error of the walk (never raised by the walk itself).
#[derive(Debug)]
struct Stop(String);

impl std::fmt::Display for Stop {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for Stop {}

impl ser::Error for Stop {
    fn custom<M: std::fmt::Display>(m: M) -> Self {
        Stop(m.to_string())
    }
}

impl Walker<'_> {
    /// The value of the child `segment` of the current path: stored where a field asks for it,
    /// walked into where a field lies below it, skipped otherwise.
    fn child<T: Serialize + ?Sized>(&mut self, step: Step, value: &T) -> Result<(), Stop> {
        let depth = self.depth;
        let mut below = 0u128;
        let mut bits = self.active;
        while bits != 0 {
            let i = bits.trailing_zeros() as usize;
            bits &= bits - 1;
            let p = &self.fields[i].0;
            if p.len() > depth && step.is(&p[depth]) {
                if p.len() == depth + 1 {
                    self.out[i] = serde_json::to_value(value).ok();
                } else {
                    below |= 1 << i;
                }
            }
        }
        if below != 0 {
            let outer = self.active;
            (self.active, self.depth) = (below, depth + 1);
            let r = value.serialize(&mut *self);
            (self.active, self.depth) = (outer, depth);
            r?;
        }
        Ok(())
    }
}

macro_rules! leaf {
    ($($name:ident: $t:ty),*) => {
        $(fn $name(self, _: $t) -> Result<(), Stop> { Ok(()) })*
    };
}

impl<'b, 'a> ser::Serializer for &'b mut Walker<'a> {
    type Ok = ();
    type Error = Stop;
    type SerializeSeq = Seq<'b, 'a>;
    type SerializeTuple = Seq<'b, 'a>;
    type SerializeTupleStruct = Seq<'b, 'a>;
    type SerializeTupleVariant = Impossible<(), Stop>;
    type SerializeMap = Map<'b, 'a>;
    type SerializeStruct = Self;
    type SerializeStructVariant = Impossible<(), Stop>;

    leaf!(serialize_bool: bool, serialize_i8: i8, serialize_i16: i16, serialize_i32: i32,
        serialize_i64: i64, serialize_u8: u8, serialize_u16: u16, serialize_u32: u32,
        serialize_u64: u64, serialize_f32: f32, serialize_f64: f64, serialize_char: char,
        serialize_str: &str, serialize_bytes: &[u8]);

    fn serialize_none(self) -> Result<(), Stop> {
        Ok(())
    }
    fn serialize_some<T: Serialize + ?Sized>(self, v: &T) -> Result<(), Stop> {
        v.serialize(self)
    }
    fn serialize_unit(self) -> Result<(), Stop> {
        Ok(())
    }
    fn serialize_unit_struct(self, _: &'static str) -> Result<(), Stop> {
        Ok(())
    }
    fn serialize_unit_variant(self, _: &'static str, _: u32, _: &'static str) -> Result<(), Stop> {
        Ok(())
    }
    fn serialize_newtype_struct<T: Serialize + ?Sized>(
        self,
        _: &'static str,
        v: &T,
    ) -> Result<(), Stop> {
        v.serialize(self)
    }
    fn serialize_newtype_variant<T: Serialize + ?Sized>(
        self,
        _: &'static str,
        _: u32,
        variant: &'static str,
        v: &T,
    ) -> Result<(), Stop> {
        self.child(Step::Name(variant), v)
    }
    fn serialize_seq(self, _: Option<usize>) -> Result<Seq<'b, 'a>, Stop> {
        Ok(Seq { w: self, index: 0 })
    }
    fn serialize_tuple(self, _: usize) -> Result<Seq<'b, 'a>, Stop> {
        Ok(Seq { w: self, index: 0 })
    }
    fn serialize_tuple_struct(self, _: &'static str, _: usize) -> Result<Seq<'b, 'a>, Stop> {
        Ok(Seq { w: self, index: 0 })
    }
    fn serialize_tuple_variant(
        self,
        _: &'static str,
        _: u32,
        _: &'static str,
        _: usize,
    ) -> Result<Self::SerializeTupleVariant, Stop> {
        Err(Stop("tuple variants are not walked".into()))
    }
    fn serialize_map(self, _: Option<usize>) -> Result<Map<'b, 'a>, Stop> {
        Ok(Map { w: self, key: None })
    }
    fn serialize_struct(self, _: &'static str, _: usize) -> Result<Self, Stop> {
        Ok(self)
    }
    fn serialize_struct_variant(
        self,
        _: &'static str,
        _: u32,
        _: &'static str,
        _: usize,
    ) -> Result<Self::SerializeStructVariant, Stop> {
        Err(Stop("struct variants are not walked".into()))
    }
}

impl ser::SerializeStruct for &mut Walker<'_> {
    type Ok = ();
    type Error = Stop;
    fn serialize_field<T: Serialize + ?Sized>(
        &mut self,
        key: &'static str,
        value: &T,
    ) -> Result<(), Stop> {
        self.child(Step::Name(key), value)
    }
    fn end(self) -> Result<(), Stop> {
        Ok(())
    }
}

/// A sequence being walked: its elements are the children `0`, `1`, …
struct Seq<'b, 'a> {
    w: &'b mut Walker<'a>,
    index: usize,
}

impl Seq<'_, '_> {
    fn element<T: Serialize + ?Sized>(&mut self, v: &T) -> Result<(), Stop> {
        let i = self.index;
        self.index += 1;
        self.w.child(Step::Index(i), v)
    }
}

impl ser::SerializeSeq for Seq<'_, '_> {
    type Ok = ();
    type Error = Stop;
    fn serialize_element<T: Serialize + ?Sized>(&mut self, v: &T) -> Result<(), Stop> {
        self.element(v)
    }
    fn end(self) -> Result<(), Stop> {
        Ok(())
    }
}

impl ser::SerializeTuple for Seq<'_, '_> {
    type Ok = ();
    type Error = Stop;
    fn serialize_element<T: Serialize + ?Sized>(&mut self, v: &T) -> Result<(), Stop> {
        self.element(v)
    }
    fn end(self) -> Result<(), Stop> {
        Ok(())
    }
}

impl ser::SerializeTupleStruct for Seq<'_, '_> {
    type Ok = ();
    type Error = Stop;
    fn serialize_field<T: Serialize + ?Sized>(&mut self, v: &T) -> Result<(), Stop> {
        self.element(v)
    }
    fn end(self) -> Result<(), Stop> {
        Ok(())
    }
}

/// A map being walked: string keys are children.
struct Map<'b, 'a> {
    w: &'b mut Walker<'a>,
    key: Option<String>,
}

impl ser::SerializeMap for Map<'_, '_> {
    type Ok = ();
    type Error = Stop;
    fn serialize_key<T: Serialize + ?Sized>(&mut self, key: &T) -> Result<(), Stop> {
        self.key = match serde_json::to_value(key) {
            Ok(Value::String(s)) => Some(s),
            Ok(other) => Some(other.to_string()),
            Err(_) => None,
        };
        Ok(())
    }
    fn serialize_value<T: Serialize + ?Sized>(&mut self, v: &T) -> Result<(), Stop> {
        match self.key.take() {
            Some(k) => self.w.child(Step::Key(k), v),
            None => Ok(()),
        }
    }
    fn end(self) -> Result<(), Stop> {
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde::Serialize;

    #[derive(Serialize)]
    struct Wheel {
        side: &'static str,
        force_n: [f64; 3],
        none: Option<f64>,
    }

    #[derive(Serialize)]
    struct Result {
        iterations: usize,
        residual: f64,
        wheels: [Wheel; 2],
    }

    /// The picked values equal what a lookup in the full JSON tree gives.
    #[test]
    fn picks_what_the_json_tree_holds() {
        let r = Result {
            iterations: 6,
            residual: f64::NAN,
            wheels: [
                Wheel {
                    side: "left",
                    force_n: [1.0, 2.5e-7, 3.0],
                    none: None,
                },
                Wheel {
                    side: "right",
                    force_n: [4.0, 5.0, 6.0],
                    none: Some(7.0),
                },
            ],
        };
        let paths = [
            "iterations",
            "residual",
            "wheels.1.force_n.1",
            "wheels.0.side",
            "wheels.0.none",
            "wheels.1",
            "wheels.2.side",
            "nothing",
        ];
        let fields: Vec<FieldPath> = paths.iter().map(|p| FieldPath::parse(p).unwrap()).collect();
        let got = pick(&r, &fields);
        let tree = serde_json::to_value(&r).unwrap();
        for (p, g) in paths.iter().zip(&got) {
            let want = p
                .split('.')
                .try_fold(&tree, |v, s| match s.parse::<usize>() {
                    Ok(i) => v.get(i),
                    Err(_) => v.get(s),
                });
            assert_eq!(g.as_ref(), want, "{p}");
        }
        // A map (the conicity analysis' result) is walked by its keys.
        let m = serde_json::json!({"amplitude_3mm": 0.2});
        assert_eq!(
            pick(&m, &[FieldPath::parse("amplitude_3mm").unwrap()])[0],
            Some(0.2.into())
        );
    }
}
