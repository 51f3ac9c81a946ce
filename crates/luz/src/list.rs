//! Display lists (OpenGL 1.5 section 5.4).
//!
//! A list is the sequence of commands compiled into it, over typed, already-decoded arguments.
//! The commands that carry vertex data ([`Command`]: glBegin, glEnd, glVertex, glColor,
//! glNormal, glTexCoord) are stored inline, a one-word opcode and only the floats the command
//! needs (glVertex2f keeps 2), so a list of many vertices costs about what its data does; any
//! other command is stored as a closure. Executing a list runs them in order on the context;
//! their errors are recorded as if the commands had been called then.
//! Invariants: only commands the spec says are compiled are ever stored (the C boundary routes
//! the others straight to the context); a command decodes to exactly the values it was
//! compiled with (the short forms are chosen by comparing bits); storage grows fallibly, and a
//! command that finds no room is not stored (GL_OUT_OF_MEMORY), nor are the later ones.

use crate::alloc;
use crate::state::raster::PrimitiveMode;
use crate::Context;
use luz_core::{GlError, GlResult, Vec3, Vec4};

/// A compiled command other than a [`Command`].
pub type ListCommand = Box<dyn Fn(&mut Context) -> GlResult + Send + Sync>;

/// The commands that display lists store inline, with their typed arguments.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Command {
    Begin(PrimitiveMode),
    End,
    Vertex(Vec4),
    Color(Vec4),
    Normal(Vec3),
    /// glMultiTexCoord (glTexCoord is unit 0); the caller checked the unit.
    TexCoord(usize, Vec4),
}

impl Command {
    /// Runs the command on `c`, as its entry point would.
    #[inline]
    pub fn run(self, c: &mut Context) -> GlResult {
        match self {
            Command::Begin(mode) => c.begin(mode),
            Command::End => c.end(),
            Command::Vertex(p) => c.vertex(p),
            Command::Color(v) => c.color(v),
            Command::Normal(n) => c.normal(n),
            Command::TexCoord(unit, t) => c.tex_coord(unit, t),
        }
    }
}

/// One stored command: what it is and how many of the list's floats it reads.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Op {
    Begin(PrimitiveMode),
    End,
    /// 2, 3 or 4 coordinates (the missing z is 0, w is 1).
    Vertex(u8),
    /// 3 or 4 components (the missing alpha is 1).
    Color(u8),
    Normal,
    /// 1 to 4 coordinates (the missing t and r are 0, q is 1).
    TexCoord { unit: u8, size: u8 },
    /// The next of the list's closures.
    Closure,
}

fn same(a: f32, b: f32) -> bool {
    a.to_bits() == b.to_bits()
}

/// How many leading components of `v` are needed when the rest are (0, 0, 1) from `from`
/// on: e.g. a vertex (x, y, 0, 1) needs 2.
fn needed(v: Vec4, from: usize) -> usize {
    let c = v.to_array();
    let tail = [0.0, 0.0, 0.0, 1.0];
    let mut n = 4;
    while n > from && same(c[n - 1], tail[n - 1]) {
        n -= 1;
    }
    n
}

/// The vector of the `n` stored components `f`, completed with (0, 0, 0, 1).
fn completed(f: &[f32]) -> Vec4 {
    let mut c = [0.0, 0.0, 0.0, 1.0];
    c[..f.len()].copy_from_slice(f);
    Vec4::new(c[0], c[1], c[2], c[3])
}

/// One command of a list, as [`DisplayList::for_each`] hands it out.
pub enum Entry<'a> {
    Command(Command),
    Closure(&'a ListCommand),
}

#[derive(Default)]
pub struct DisplayList {
    ops: Vec<Op>,
    floats: Vec<f32>,
    closures: Vec<ListCommand>,
    /// A command found no room: the later ones are GL_OUT_OF_MEMORY at once (no retry of an
    /// allocation that just failed, once per command).
    out_of_memory: bool,
}

impl DisplayList {
    /// The number of commands compiled.
    pub fn len(&self) -> usize {
        self.ops.len()
    }

    pub fn is_empty(&self) -> bool {
        self.ops.is_empty()
    }

    /// Appends `c`; GL_OUT_OF_MEMORY (and the list unchanged) when there is no room.
    pub fn push_command(&mut self, c: Command) -> GlResult {
        let (op, data, n): (Op, [f32; 4], usize) = match c {
            Command::Begin(mode) => (Op::Begin(mode), [0.0; 4], 0),
            Command::End => (Op::End, [0.0; 4], 0),
            Command::Vertex(p) => {
                let n = needed(p, 2);
                (Op::Vertex(n as u8), p.to_array(), n)
            }
            Command::Color(v) => {
                let n = needed(v, 3);
                (Op::Color(n as u8), v.to_array(), n)
            }
            Command::Normal(v) => (Op::Normal, [v.x, v.y, v.z, 0.0], 3),
            Command::TexCoord(unit, t) => {
                let n = needed(t, 1);
                // Units are below MAX_TEXTURE_UNITS; a larger one stays out of range (ignored).
                let unit = u8::try_from(unit).unwrap_or(u8::MAX);
                (Op::TexCoord { unit, size: n as u8 }, t.to_array(), n)
            }
        };
        self.room(1, n, 0)?;
        self.ops.push(op);
        self.floats.extend_from_slice(&data[..n]);
        Ok(())
    }

    /// Appends a closure command; GL_OUT_OF_MEMORY (and the list unchanged) when there is no
    /// room.
    pub fn push_closure(&mut self, f: ListCommand) -> GlResult {
        self.room(1, 0, 1)?;
        self.ops.push(Op::Closure);
        self.closures.push(f);
        Ok(())
    }

    /// Makes room for `ops` opcodes, `floats` floats and `closures` closures.
    fn room(&mut self, ops: usize, floats: usize, closures: usize) -> GlResult {
        if self.out_of_memory {
            return Err(GlError::OutOfMemory);
        }
        let r = alloc::reserve(&mut self.ops, ops)
            .and_then(|_| alloc::reserve(&mut self.floats, floats))
            .and_then(|_| alloc::reserve(&mut self.closures, closures));
        self.out_of_memory = r.is_err();
        r
    }

    /// Calls `f` with each command in order, decoded.
    pub fn for_each(&self, mut f: impl FnMut(Entry<'_>)) {
        let mut floats = self.floats.as_slice();
        let mut closures = self.closures.iter();
        let mut take = |n: usize| {
            let (head, rest) = floats.split_at(n.min(floats.len()));
            floats = rest;
            head
        };
        for op in &self.ops {
            let entry = match *op {
                Op::Begin(mode) => Entry::Command(Command::Begin(mode)),
                Op::End => Entry::Command(Command::End),
                Op::Vertex(n) => Entry::Command(Command::Vertex(completed(take(n as usize)))),
                Op::Color(n) => Entry::Command(Command::Color(completed(take(n as usize)))),
                Op::Normal => {
                    let v = completed(take(3));
                    Entry::Command(Command::Normal(Vec3::new(v.x, v.y, v.z)))
                }
                Op::TexCoord { unit, size } => {
                    Entry::Command(Command::TexCoord(unit as usize, completed(take(size as usize))))
                }
                Op::Closure => match closures.next() {
                    Some(c) => Entry::Closure(c),
                    None => continue,
                },
            };
            f(entry);
        }
    }
}

/// glNewList's mode.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ListMode {
    Compile,
    CompileAndExecute,
}

/// The list being compiled.
pub struct ListBuilder {
    pub name: u32,
    pub mode: ListMode,
    pub list: DisplayList,
}

#[cfg(test)]
mod tests {
    use super::*;

    fn decoded(list: &DisplayList) -> Vec<Command> {
        let mut out = Vec::new();
        list.for_each(|e| {
            if let Entry::Command(c) = e {
                out.push(c)
            }
        });
        out
    }

    /// The command's kind and the bits of its arguments.
    fn bits(c: &Command) -> (u32, Vec<u32>) {
        let v4 = |v: &Vec4| v.to_array().iter().map(|x| x.to_bits()).collect::<Vec<u32>>();
        match c {
            Command::Begin(m) => (0, vec![*m as u32]),
            Command::End => (1, vec![]),
            Command::Vertex(v) => (2, v4(v)),
            Command::Color(v) => (3, v4(v)),
            Command::Normal(n) => (4, vec![n.x.to_bits(), n.y.to_bits(), n.z.to_bits()]),
            Command::TexCoord(u, v) => (5 + *u as u32, v4(v)),
        }
    }

    #[test]
    fn commands_decode_to_the_bits_they_were_compiled_with() {
        let odd = [0.0, -0.0, 1.0, -1.0, f32::NAN, f32::INFINITY, 0.5, f32::MIN_POSITIVE];
        let mut commands = vec![Command::Begin(PrimitiveMode::Triangles)];
        let mut k = 0usize;
        let mut next = || {
            k = k.wrapping_mul(2654435761).wrapping_add(7);
            odd[(k >> 3) % odd.len()]
        };
        for _ in 0..500 {
            let v = Vec4::new(next(), next(), next(), next());
            commands.push(Command::Vertex(v));
            commands.push(Command::Color(v));
            commands.push(Command::TexCoord(3, v));
            commands.push(Command::Normal(Vec3::new(v.x, v.y, v.z)));
        }
        commands.push(Command::Vertex(Vec4::new(2.0, 3.0, 0.0, 1.0)));
        commands.push(Command::Color(Vec4::new(0.25, 0.5, 0.75, 1.0)));
        commands.push(Command::TexCoord(0, Vec4::new(0.5, 0.0, 0.0, 1.0)));
        commands.push(Command::End);
        let mut list = DisplayList::default();
        for c in &commands {
            list.push_command(*c).unwrap();
        }
        list.push_closure(Box::new(|_| Ok(()))).unwrap();
        assert_eq!(list.len(), commands.len() + 1);
        let got = decoded(&list);
        assert_eq!(got.len(), commands.len());
        for (a, b) in got.iter().zip(&commands) {
            assert_eq!(bits(a), bits(b), "{a:?} vs {b:?}");
        }
    }

    #[test]
    fn short_forms_store_only_the_floats_needed() {
        let mut list = DisplayList::default();
        list.push_command(Command::Vertex(Vec4::new(1.0, 2.0, 0.0, 1.0))).unwrap();
        assert_eq!(list.floats.len(), 2);
        list.push_command(Command::Vertex(Vec4::new(1.0, 2.0, -0.0, 1.0))).unwrap();
        assert_eq!(list.floats.len(), 5, "-0 is not the 0 that glVertex2 gives");
        list.push_command(Command::Color(Vec4::new(0.1, 0.2, 0.3, 1.0))).unwrap();
        assert_eq!(list.floats.len(), 8);
        assert!(std::mem::size_of::<Op>() <= 4);
    }
}
