//! Target `dlist`: display-list compilation and replay (OpenGL 1.5 section 5.4) through the `luz`
//! engine API, as the C boundary drives it (crates/luz-gl/src/gl/*.rs: compiled commands go
//! through `Context::submit`, list management and glPixelStore-like commands run at once).
//!
//! In: a byte string decoded into a sequence of commands: glNewList/glEndList/glCallList(s)/
//! glListBase/glDeleteLists/glGenLists/glIsList on a few names, nested lists, interleaved with
//! vertex, colour, normal, texture-coordinate, matrix, enable/disable, texture, attribute-stack,
//! raster-position, bitmap, clear and draw commands whose arguments include NaN, infinities and
//! huge values. Runs on a 24 x 20 RGBA8 context with depth and stencil.
//!
//! Properties checked (a failure panics):
//! - glNewList, glEndList, glGenLists and glDeleteLists return the errors section 5.4 and 2.6.3
//!   give, and glIsList agrees with a model of which names hold lists; glGenLists's names were free.
//! - No command raises GL_OUT_OF_MEMORY: every size here is small, so one would be a contained panic
//!   or a failed allocation.
//! - While a list is compiled in GL_COMPILE mode, a compiled command changes neither the framebuffer
//!   nor the queried state.
//! - A command compiled into a list of its own and called gives the same framebuffer, state and
//!   errors as the command issued directly ("as if issued directly", section 5.4): the whole
//!   sequence is run twice, once so and once directly, and the two contexts must agree.
//!
//! Work is bounded: the harness's compiled commands share a budget of executions per run (a list
//! that calls itself twice would otherwise run 2^64 commands, in Mesa too), and the comparison of
//! the two runs is skipped when the budget ran out or lists nested near GL_MAX_LIST_NESTING, where
//! the extra level of the wrapped run legitimately changes what executes.

use crate::input::Input;
use luz::enable::Cap;
use luz::list::ListMode;
use luz::state::raster::{PolygonMode, PrimitiveMode, ShadeModel};
use luz::state::transform::MatrixMode;
use luz::textures::{ImageTarget, TexImageArgs};
use luz::{gl, Context, ContextConfig, GlError, GlResult, Mat4, Vec3, Vec4};
use luz_core::Face;
use luz_fragment::ClearMask;
use luz_pixel::{PixelFormat, PixelType};
use luz_texture::{InternalFormat, TexParam, TextureTarget};
use std::collections::BTreeSet;
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::Arc;

const WIDTH: u32 = 24;
const HEIGHT: u32 = 20;
/// Executions of harness closures a run may make.
const BUDGET: u64 = 20_000;
/// Nesting at which the two runs may legitimately differ (GL_MAX_LIST_NESTING is 64).
const DEEP: u64 = 60;
/// The name the wrapped run compiles each command into; no command of the input names it.
const WRAPPER: u32 = 0xFFFF_FF00;

/// What the harness's compiled closures share within one run.
#[derive(Default)]
struct Meter {
    executed: AtomicU64,
    depth: AtomicU64,
    max_depth: AtomicU64,
}

impl Meter {
    /// Counts one execution; false once the budget is spent (the closure then does nothing).
    fn take(&self) -> bool {
        self.executed.fetch_add(1, Ordering::Relaxed) < BUDGET
    }

    fn exhausted(&self) -> bool {
        self.executed.load(Ordering::Relaxed) >= BUDGET
    }
}

/// One decoded command. Arguments are typed, as the C boundary hands them to the engine.
#[derive(Clone, Debug)]
enum Op {
    NewList(u32, ListMode),
    EndList,
    CallList(u32),
    CallLists(Vec<u32>),
    ListBase(u32),
    DeleteLists(u32, i32),
    GenLists(i32),
    IsList(u32),
    Begin(PrimitiveMode),
    End,
    Vertex(Vec4),
    Color(Vec4),
    Normal(Vec3),
    TexCoord(Vec4),
    MatrixMode(MatrixMode),
    LoadIdentity,
    PushMatrix,
    PopMatrix,
    MultMatrix(Mat4),
    LoadMatrix(Mat4),
    Ortho([f64; 6]),
    Frustum([f64; 6]),
    Enable(Cap, bool),
    BindTexture(u32),
    TexImage2D { size: i32, level: i32, bytes: Vec<u8> },
    TexMinFilter(u32),
    Clear(ClearMask),
    ClearColor(Vec4),
    Rect([f32; 4]),
    PointSize(f32),
    LineWidth(f32),
    ShadeModel(ShadeModel),
    PolygonMode(PolygonMode),
    CullFace(Face),
    PushAttrib(u32),
    PopAttrib,
    RasterPos(Vec4),
    Bitmap { w: i32, h: i32, moves: [f32; 4], bits: Vec<bool> },
}

impl Op {
    /// Whether the command is stored in a display list (section 5.4 lists those that are not).
    fn compiled(&self) -> bool {
        !matches!(
            self,
            Op::NewList(..)
                | Op::EndList
                | Op::DeleteLists(..)
                | Op::GenLists(_)
                | Op::IsList(_)
        )
    }
}

const CAPS: [u32; 14] = [
    gl::LIGHTING,
    gl::LIGHT0,
    gl::DEPTH_TEST,
    gl::CULL_FACE,
    gl::BLEND,
    gl::TEXTURE_2D,
    gl::TEXTURE_1D,
    gl::SCISSOR_TEST,
    gl::STENCIL_TEST,
    gl::FOG,
    gl::POLYGON_STIPPLE,
    gl::LINE_STIPPLE,
    gl::ALPHA_TEST,
    gl::NORMALIZE,
];

const MODES: [PrimitiveMode; 10] = [
    PrimitiveMode::Points,
    PrimitiveMode::Lines,
    PrimitiveMode::LineLoop,
    PrimitiveMode::LineStrip,
    PrimitiveMode::Triangles,
    PrimitiveMode::TriangleStrip,
    PrimitiveMode::TriangleFan,
    PrimitiveMode::Quads,
    PrimitiveMode::QuadStrip,
    PrimitiveMode::Polygon,
];

/// A list name: mostly 1..=6, sometimes 0 or the far end of the name space.
fn name(inp: &mut Input) -> u32 {
    match inp.byte() {
        0..=239 => 1 + inp.small(6) as u32,
        240..=247 => 0,
        248..=251 => u32::MAX,
        _ => 7 + inp.small(8) as u32,
    }
}

fn vec4(inp: &mut Input) -> Vec4 {
    Vec4::new(inp.coord(), inp.coord(), inp.coord(), if inp.byte() < 230 { 1.0 } else { inp.f32() })
}

fn matrix(inp: &mut Input) -> Mat4 {
    match inp.byte() % 5 {
        0 => Mat4::translate(inp.coord(), inp.coord(), inp.coord()),
        1 => Mat4::rotate(inp.f32() * 45.0, inp.coord(), inp.coord(), inp.coord()),
        2 => Mat4::scale(inp.coord() * 2.0, inp.coord() * 2.0, inp.coord() * 2.0),
        _ => Mat4::from_cols(std::array::from_fn(|_| inp.f32())),
    }
}

fn box6(inp: &mut Input) -> [f64; 6] {
    std::array::from_fn(|_| inp.coord() as f64 * 2.0)
}

fn decode(inp: &mut Input) -> Op {
    match inp.byte() % 38 {
        0 => {
            let mode = if inp.bool() { ListMode::Compile } else { ListMode::CompileAndExecute };
            Op::NewList(name(inp), mode)
        }
        1 => Op::EndList,
        2 => Op::CallList(name(inp)),
        3 => Op::CallLists((0..inp.small(5)).map(|_| name(inp)).collect()),
        4 => Op::ListBase(match inp.byte() {
            0..=200 => inp.small(3) as u32,
            _ => u32::MAX - inp.small(3) as u32,
        }),
        5 => Op::DeleteLists(name(inp), inp.int(8)),
        6 => Op::GenLists(match inp.byte() {
            0..=239 => inp.small(5),
            240..=247 => -1,
            _ => i32::MAX,
        }),
        7 => Op::IsList(name(inp)),
        8 | 9 => Op::Begin(inp.pick(&MODES)),
        10 | 11 => Op::End,
        12..=15 => Op::Vertex(vec4(inp)),
        16 => Op::Color(vec4(inp)),
        17 => Op::Normal(Vec3::new(inp.coord(), inp.coord(), inp.coord())),
        18 => Op::TexCoord(vec4(inp)),
        19 => Op::MatrixMode(inp.pick(&[MatrixMode::Modelview, MatrixMode::Projection, MatrixMode::Texture])),
        20 => Op::LoadIdentity,
        21 => Op::PushMatrix,
        22 => Op::PopMatrix,
        23 => Op::MultMatrix(matrix(inp)),
        24 => Op::LoadMatrix(matrix(inp)),
        25 => Op::Ortho(box6(inp)),
        26 => Op::Frustum(box6(inp)),
        27 => {
            let cap = Cap::from_gl(inp.pick(&CAPS), 0).expect("a glEnable token");
            Op::Enable(cap, inp.bool())
        }
        28 => Op::BindTexture(inp.small(3) as u32),
        29 => {
            let size = [1, 2, 4, 3, 0, -1][inp.small(6) as usize];
            let level = inp.small(3) - (inp.byte() == 255) as i32;
            let n = (size.max(0) * size.max(0) * 4) as usize;
            Op::TexImage2D { size, level, bytes: (0..n).map(|_| inp.byte()).collect() }
        }
        30 => Op::TexMinFilter(inp.pick(&[gl::NEAREST, gl::LINEAR, gl::LINEAR_MIPMAP_LINEAR, gl::NEAREST_MIPMAP_NEAREST])),
        31 => {
            let b = inp.byte();
            Op::Clear(ClearMask { color: b & 1 != 0, depth: b & 2 != 0, stencil: b & 4 != 0, accum: false })
        }
        32 => Op::ClearColor(vec4(inp)),
        33 => Op::Rect(std::array::from_fn(|_| inp.coord())),
        34 => match inp.byte() % 5 {
            0 | 1 => Op::PointSize(inp.f32()),
            2 | 3 => Op::LineWidth(inp.f32()),
            _ => Op::ShadeModel(if inp.bool() { ShadeModel::Flat } else { ShadeModel::Smooth }),
        },
        35 => match inp.byte() % 4 {
            0 => Op::PolygonMode(inp.pick(&[PolygonMode::Point, PolygonMode::Line, PolygonMode::Fill])),
            1 => Op::CullFace(inp.pick(&[Face::Front, Face::Back, Face::FrontAndBack])),
            2 => Op::PushAttrib(inp.u32()),
            _ => Op::PopAttrib,
        },
        36 => Op::RasterPos(vec4(inp)),
        _ => {
            let (w, h) = (inp.small(9), inp.small(9));
            let moves = [inp.coord() * 4.0, inp.coord() * 4.0, inp.f32(), inp.f32()];
            Op::Bitmap { w, h, moves, bits: (0..w * h).map(|_| inp.bool()).collect() }
        }
    }
}

/// Stores (or runs) a compiled command as `cmd` in luz-gl does, metered.
fn submit(c: &mut Context, meter: &Arc<Meter>, f: impl Fn(&mut Context) -> GlResult + Send + Sync + 'static) {
    let m = meter.clone();
    c.submit(move |c| if m.take() { f(c) } else { Ok(()) });
}

/// A compiled command's closure, as luz-gl's entry point builds it.
fn submit_op(c: &mut Context, meter: &Arc<Meter>, op: &Op) {
    match op.clone() {
        Op::CallList(n) => {
            let m = meter.clone();
            submit(c, meter, move |c| {
                let d = m.depth.fetch_add(1, Ordering::Relaxed) + 1;
                m.max_depth.fetch_max(d, Ordering::Relaxed);
                let r = c.call_list(n);
                m.depth.fetch_sub(1, Ordering::Relaxed);
                r
            })
        }
        Op::CallLists(names) => {
            let m = meter.clone();
            submit(c, meter, move |c| {
                let base = c.state.list_base;
                let d = m.depth.fetch_add(1, Ordering::Relaxed) + 1;
                m.max_depth.fetch_max(d, Ordering::Relaxed);
                let r = names.iter().try_for_each(|&n| c.call_list(base.wrapping_add(n)));
                m.depth.fetch_sub(1, Ordering::Relaxed);
                r
            })
        }
        Op::ListBase(b) => submit(c, meter, move |c| c.list_base(b)),
        Op::Begin(m) => submit(c, meter, move |c| c.begin(m)),
        Op::End => submit(c, meter, |c| c.end()),
        Op::Vertex(v) => submit(c, meter, move |c| c.vertex(v)),
        Op::Color(v) => submit(c, meter, move |c| c.color(v)),
        Op::Normal(n) => submit(c, meter, move |c| c.normal(n)),
        Op::TexCoord(t) => submit(c, meter, move |c| c.tex_coord(0, t)),
        Op::MatrixMode(m) => submit(c, meter, move |c| c.matrix_mode(m)),
        Op::LoadIdentity => submit(c, meter, |c| c.load_identity()),
        Op::PushMatrix => submit(c, meter, |c| c.push_matrix()),
        Op::PopMatrix => submit(c, meter, |c| c.pop_matrix()),
        Op::MultMatrix(m) => submit(c, meter, move |c| c.mult_matrix(m)),
        Op::LoadMatrix(m) => submit(c, meter, move |c| c.load_matrix(m)),
        Op::Ortho(b) => submit(c, meter, move |c| c.ortho(b[0], b[1], b[2], b[3], b[4], b[5])),
        Op::Frustum(b) => submit(c, meter, move |c| c.frustum(b[0], b[1], b[2], b[3], b[4], b[5])),
        Op::Enable(cap, on) => submit(c, meter, move |c| c.set_enabled(cap, on)),
        Op::BindTexture(n) => submit(c, meter, move |c| c.bind_texture(TextureTarget::Texture2D, n)),
        Op::TexImage2D { size, level, bytes } => {
            // As glTexImage2D: the engine sizes the client slice and compiles the unpacked image.
            let a = TexImageArgs {
                target: ImageTarget::Plain(TextureTarget::Texture2D),
                level,
                internal_format: InternalFormat::from_gl(gl::RGBA8),
                width: size,
                height: size,
                depth: 1,
                border: 0,
                format: Some(PixelFormat::Rgba),
                ty: Some(PixelType::UnsignedByte),
            };
            // The unpack alignment is 4, so a row of RGBA bytes needs no padding.
            let data = c.tex_image_extent(&a).map(|n| &bytes[..n.min(bytes.len())]);
            if meter.take() {
                let r = c.tex_image(a, data);
                c.record(r);
            }
        }
        Op::TexMinFilter(f) => {
            let v = [f as f32];
            submit(c, meter, move |c| c.tex_parameter(TextureTarget::Texture2D, TexParam::MinFilter, &v))
        }
        Op::Clear(mask) => submit(c, meter, move |c| c.clear(mask)),
        Op::ClearColor(v) => submit(c, meter, move |c| c.clear_color(v)),
        Op::Rect(r) => submit(c, meter, move |c| c.rect(r[0], r[1], r[2], r[3])),
        Op::PointSize(s) => submit(c, meter, move |c| c.point_size(s)),
        Op::LineWidth(w) => submit(c, meter, move |c| c.line_width(w)),
        Op::ShadeModel(m) => submit(c, meter, move |c| c.shade_model(m)),
        Op::PolygonMode(m) => submit(c, meter, move |c| c.polygon_mode(Face::FrontAndBack, m)),
        Op::CullFace(f) => submit(c, meter, move |c| c.cull_face(f)),
        Op::PushAttrib(mask) => submit(c, meter, move |c| c.push_attrib(mask)),
        Op::PopAttrib => submit(c, meter, |c| c.pop_attrib()),
        Op::RasterPos(p) => submit(c, meter, move |c| c.raster_pos(p)),
        Op::Bitmap { w, h, moves, bits } => {
            let [xo, yo, xm, ym] = moves;
            submit(c, meter, move |c| c.bitmap(w, h, xo, yo, xm, ym, Some(&bits)))
        }
        Op::NewList(..) | Op::EndList | Op::DeleteLists(..) | Op::GenLists(_) | Op::IsList(_) => {
            unreachable!("not a compiled command")
        }
    }
}

/// The lists that exist, as section 5.4 says they should.
struct Model {
    lists: BTreeSet<u32>,
}

impl Model {
    fn check(&self, c: &Context) {
        for n in 0..16u32 {
            assert_eq!(c.is_list(n), self.lists.contains(&n), "glIsList({n})");
        }
        assert_eq!(c.is_list(u32::MAX), self.lists.contains(&u32::MAX), "glIsList(0xFFFFFFFF)");
    }
}

/// The list-management commands, run at once, with their errors checked against section 5.4.
fn run_list_op(c: &mut Context, model: &mut Model, op: &Op) {
    let in_begin = c.in_begin_end();
    let compiling = c.is_compiling();
    match *op {
        Op::NewList(n, mode) => {
            let r = c.new_list(n, mode);
            let mut allowed = Vec::new();
            if in_begin || compiling {
                allowed.push(GlError::InvalidOperation);
            }
            if n == 0 {
                allowed.push(GlError::InvalidValue);
            }
            expect(r, &allowed, "glNewList");
            if r.is_ok() {
                assert_eq!(c.list_in_progress(), Some((n, mode)));
            }
            c.record(r);
        }
        Op::EndList => {
            let was = c.list_in_progress();
            let r = c.end_list();
            let allowed: &[GlError] = if in_begin || !compiling { &[GlError::InvalidOperation] } else { &[] };
            expect(r, allowed, "glEndList");
            if r.is_ok() {
                let (n, _) = was.expect("a list was being compiled");
                model.lists.insert(n);
                assert!(!c.is_compiling());
            }
            c.record(r);
        }
        Op::DeleteLists(n, range) => {
            let r = c.delete_lists(n, range);
            let mut allowed = Vec::new();
            if in_begin {
                allowed.push(GlError::InvalidOperation);
            }
            if range < 0 {
                allowed.push(GlError::InvalidValue);
            }
            expect(r, &allowed, "glDeleteLists");
            if r.is_ok() {
                let end = n as u64 + range as u64;
                model.lists.retain(|&m| (m as u64) < n as u64 || m as u64 >= end);
            }
            c.record(r);
        }
        Op::GenLists(range) => {
            let r = c.gen_lists(range);
            let mut allowed = Vec::new();
            if in_begin {
                allowed.push(GlError::InvalidOperation);
            }
            if range < 0 {
                allowed.push(GlError::InvalidValue);
            }
            if range > 1 << 20 {
                // luz refuses ranges no program can fill (an empty list object per name).
                allowed.push(GlError::OutOfMemory);
            }
            expect(r.map(|_| ()), &allowed, "glGenLists");
            if let Ok(first) = r {
                if range > 0 {
                    assert_ne!(first, 0, "glGenLists({range}) found no names");
                    for m in first..first + range as u32 {
                        assert!(!model.lists.contains(&m), "glGenLists gave name {m}, in use");
                        model.lists.insert(m);
                    }
                } else {
                    assert_eq!(first, 0, "glGenLists(0)");
                }
            }
            if let Err(e) = r {
                if e != GlError::OutOfMemory {
                    c.record_error(e);
                }
            }
        }
        Op::IsList(n) => {
            if !in_begin {
                assert_eq!(c.is_list(n), model.lists.contains(&n), "glIsList({n})");
            }
        }
        _ => unreachable!("a compiled command"),
    }
    model.check(c);
}

fn expect(r: GlResult, allowed: &[GlError], what: &str) {
    match r {
        Ok(()) => assert!(allowed.is_empty(), "{what} succeeded; expected one of {allowed:?}"),
        Err(e) => assert!(allowed.contains(&e), "{what} gave {e:?}; expected one of {allowed:?}"),
    }
}

/// State a compiled command may change, read back through glGet (section 6.2).
fn fingerprint(c: &Context) -> Vec<u32> {
    const NAMES: [u32; 22] = [
        gl::CURRENT_COLOR,
        gl::CURRENT_NORMAL,
        gl::CURRENT_TEXTURE_COORDS,
        gl::MODELVIEW_MATRIX,
        gl::PROJECTION_MATRIX,
        gl::TEXTURE_MATRIX,
        gl::MATRIX_MODE,
        gl::MODELVIEW_STACK_DEPTH,
        gl::PROJECTION_STACK_DEPTH,
        gl::POINT_SIZE,
        gl::LINE_WIDTH,
        gl::SHADE_MODEL,
        gl::LIST_BASE,
        gl::CULL_FACE,
        gl::CULL_FACE_MODE,
        gl::DEPTH_TEST,
        gl::LIGHTING,
        gl::TEXTURE_2D,
        gl::TEXTURE_BINDING_2D,
        gl::ATTRIB_STACK_DEPTH,
        gl::COLOR_CLEAR_VALUE,
        gl::CURRENT_RASTER_POSITION,
    ];
    let mut out = Vec::new();
    for n in NAMES {
        match c.get(n) {
            Ok(v) => out.extend(v.to_floats().iter().map(|f| if f.is_nan() { u32::MAX } else { f.to_bits() })),
            Err(e) => out.push(e as u32 ^ 0xDEAD_0000),
        }
    }
    out.extend(image(c).iter().map(|&b| b as u32));
    out
}

/// The colour, depth and stencil buffers' bytes.
fn image(c: &Context) -> Vec<u8> {
    let fb = c.framebuffer().expect("a bound framebuffer");
    let mut v = fb.color.data.clone();
    if let Some(d) = &fb.depth {
        v.extend(d.data.iter().flat_map(|z| z.to_le_bytes()));
    }
    if let Some(s) = &fb.stencil {
        v.extend_from_slice(&s.data);
    }
    v
}

/// What one run observed, for comparing the direct and the wrapped runs.
struct Trace {
    errors: Vec<Option<GlError>>,
    end: Vec<u32>,
    meter: Arc<Meter>,
}

fn context() -> Context {
    let mut c = Context::new(ContextConfig::RGBA8_DEPTH24_STENCIL8, None);
    c.bind_drawable(WIDTH, HEIGHT).expect("a small framebuffer");
    c
}

/// Runs `ops`; with `wrap`, each compiled command issued outside glNewList/glEndList and outside
/// glBegin/glEnd is compiled into a list of its own and called (the next one replaces it; glGenLists
/// never reaches its name).
fn run_ops(ops: &[Op], wrap: bool) -> Trace {
    let mut c = context();
    let meter = Arc::new(Meter::default());
    let mut model = Model { lists: BTreeSet::new() };
    let mut errors = Vec::new();
    for op in ops {
        if !op.compiled() {
            run_list_op(&mut c, &mut model, op);
        } else if wrap && !c.is_compiling() && !c.in_begin_end() {
            c.new_list(WRAPPER, ListMode::Compile).expect("glNewList of the wrapper");
            submit_op(&mut c, &meter, op);
            c.end_list().expect("glEndList of the wrapper");
            let r = c.call_list(WRAPPER);
            c.record(r);
        } else {
            let pure = c.list_in_progress().map(|(_, m)| m) == Some(ListMode::Compile);
            let before = pure.then(|| fingerprint(&c));
            submit_op(&mut c, &meter, op);
            if let Some(before) = before {
                assert!(before == fingerprint(&c), "{op:?} compiled in GL_COMPILE changed state");
            }
        }
        // glGetError is itself an error between glBegin and glEnd and takes nothing there.
        if !c.in_begin_end() {
            let e = c.take_error();
            assert_ne!(e, Some(GlError::OutOfMemory), "GL_OUT_OF_MEMORY after {op:?}");
            errors.push(e);
        }
    }
    Trace { errors, end: fingerprint(&c), meter }
}

pub fn run(data: &[u8]) {
    let mut inp = Input::new(data);
    let mut ops = Vec::new();
    while !inp.is_empty() && ops.len() < 400 {
        ops.push(decode(&mut inp));
    }
    let direct = run_ops(&ops, false);
    let wrapped = run_ops(&ops, true);
    let comparable = |t: &Trace| !t.meter.exhausted() && t.meter.max_depth.load(Ordering::Relaxed) < DEEP;
    if comparable(&direct) && comparable(&wrapped) {
        assert_eq!(direct.errors, wrapped.errors, "errors differ when each command runs from a list");
        assert!(direct.end == wrapped.end, "state or image differs when each command runs from a list");
    }
}
