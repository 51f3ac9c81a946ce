//! GLX 1.4 on the client side over Xlib (GLX 1.4 specification, sections 3.2–3.6), the way
//! Mesa's xlib software driver did it: no GLX extension is needed in the X server; luz renders
//! into its own framebuffer and shows it with XPutImage (MIT-SHM when the server has it).
//!
//! In: displays, visuals, windows and pixmaps of the program's Xlib connection. Out:
//! `GLXFBConfig`s (pointers to never-freed [`config::Config`]s), `GLXContext`s (a boxed
//! [`GlContext`] with [`Surface::Glx`]), GLX drawables, and images put on X drawables at
//! glXSwapBuffers and, for single-buffered drawing, at glFlush/glFinish.
//! Invariants:
//! - Xlib is opened with dlopen on first use ([`xlib::x`]); without it every call fails cleanly.
//! - A context is current in one thread at most, taken by compare-exchange ([`current`], as for
//!   OSMesa): making a context current that another thread has current is BadAccess. A context
//!   destroyed while current (in any thread) stays usable by that thread and is freed when it is
//!   released (section 3.3.7); its handle is dead to every other thread at once.
//! - The buffers belong to the drawable (GLX 1.4 section 2.2): every context made current on
//!   a drawable draws into the same `luz::SharedFramebuffer`, kept in the registry, so two
//!   contexts in two threads on one window see each other's pixels. A double-buffered
//!   drawable has a front and a back colour buffer: glXSwapBuffers shows the back one and
//!   copies it to the front (the front is what the window shows, as with Mesa's xlib driver,
//!   where the window is the front buffer); glFlush/glFinish show the front one when it is
//!   drawn into. The buffers follow the drawable's size: checked at make-current, after each
//!   glXSwapBuffers, at glViewport, and after glFlush/glFinish when the front buffer is drawn
//!   (the new size takes effect for the next frame).
//! - Errors go to the program's X error handler with GLX's error codes (error base from the
//!   server's GLX extension when it has one), never a crash; no GLX call changes state when it
//!   raises an error.

pub mod config;
pub mod xlib;
mod xfont;

use crate::current::{self, ContextCell, Owner};
use crate::{guard, ContextInfo, GlContext, Surface};
use config::{Config, Request, VisualDesc};
use luz::{ColorFormat, Context, ContextConfig};
use luz_core::gl;
use luz_fragment::ColorBufferId;
use std::ffi::{c_char, c_int, c_uint, c_ulong, c_void, CStr};
use std::sync::{Arc, Mutex};
use xlib::{Display, Gc, XVisualInfo, Xid, Xlib};

pub type GlxContext = *mut c_void;
pub type GlxFbConfig = *const Config;

// GLX error numbers (added to the error base) and request minor codes (glxproto.h).
const GLX_BAD_CONTEXT_ERR: u8 = 0;
const GLX_BAD_DRAWABLE_ERR: u8 = 2;
const GLX_BAD_PIXMAP_ERR: u8 = 3;
const GLX_BAD_FBCONFIG_ERR: u8 = 9;
const GLX_BAD_PBUFFER_ERR: u8 = 10;
const GLX_BAD_WINDOW_ERR: u8 = 12;
const X_CREATE_CONTEXT: u8 = 3;
const X_DESTROY_CONTEXT: u8 = 4;
const X_MAKE_CURRENT: u8 = 5;
const X_IS_DIRECT: u8 = 6;
const X_COPY_CONTEXT: u8 = 10;
const X_SWAP_BUFFERS: u8 = 11;
const X_CREATE_GLX_PIXMAP: u8 = 13;
const X_DESTROY_GLX_PIXMAP: u8 = 15;
const X_CREATE_PIXMAP: u8 = 22;
const X_DESTROY_PIXMAP: u8 = 23;
const X_CREATE_NEW_CONTEXT: u8 = 24;
const X_QUERY_CONTEXT: u8 = 25;
const X_MAKE_CONTEXT_CURRENT: u8 = 26;
const X_CREATE_PBUFFER: u8 = 27;
const X_DESTROY_PBUFFER: u8 = 28;
const X_GET_DRAWABLE_ATTRIBUTES: u8 = 29;
const X_CHANGE_DRAWABLE_ATTRIBUTES: u8 = 30;
const X_CREATE_WINDOW: u8 = 31;
const X_DESTROY_WINDOW: u8 = 32;

/// The error base when the server has no GLX extension to borrow one from: an arbitrary value
/// in the extension range, reported by glXQueryExtension so that programs can decode errors.
const FALLBACK_ERROR_BASE: i32 = 160;

/// Strings of glXQueryServerString / glXGetClientString / glXQueryExtensionsString.
static VENDOR: &CStr = c"luz";
static VERSION: &CStr = c"1.4";
static EXTENSIONS: &CStr = c"GLX_ARB_get_proc_address";

/// What luz knows about one display.
struct DisplayInfo {
    configs: Vec<&'static Config>,
    error_base: i32,
    event_base: i32,
    opcode: u8,
    shm: bool,
}

/// A GLX drawable that luz created (GLX windows, GLX pixmaps, pbuffers). Plain X windows are
/// not recorded: they are GLX drawables as they are (GLX 1.4 section 3.3.5).
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
enum Kind {
    Window,
    Pixmap,
    Pbuffer,
}

#[derive(Clone, Copy)]
struct DrawableRec {
    dpy: usize,
    xid: Xid,
    kind: Kind,
    config: &'static Config,
    /// The X drawable images go to (the window or pixmap; none for a pbuffer).
    target: Xid,
    width: u32,
    height: u32,
    largest: bool,
    preserved: bool,
}

struct Registry {
    displays: Vec<(usize, &'static DisplayInfo)>,
    drawables: Vec<DrawableRec>,
    /// XVisualInfo pointers luz returned, and the config each stands for.
    visuals: Vec<(usize, u64, &'static Config)>,
    /// The buffers of each drawable a context was made current on.
    buffers: Vec<DrawableBuffers>,
    /// glXSelectEvent's mask of each drawable it was called for: (display, drawable, mask).
    event_masks: Vec<(usize, Xid, c_ulong)>,
}

struct DrawableBuffers {
    dpy: usize,
    drawable: Xid,
    /// The config of the context that made them (its visual layout is the image format).
    glx_config: &'static Config,
    /// The buffers they were made with (a context of other buffers gets buffers of its own).
    config: ContextConfig,
    fb: luz::SharedFramebuffer,
}

static REGISTRY: Mutex<Registry> = Mutex::new(Registry {
    displays: Vec::new(),
    drawables: Vec::new(),
    visuals: Vec::new(),
    buffers: Vec::new(),
    event_masks: Vec::new(),
});

fn registry() -> std::sync::MutexGuard<'static, Registry> {
    REGISTRY.lock().unwrap_or_else(|e| e.into_inner())
}

/// The per-context GLX state behind [`Surface::Glx`].
pub struct GlxSurface {
    dpy: *mut Display,
    config: &'static Config,
    /// The drawables of the last make-current (0: none).
    draw: Xid,
    read: Xid,
    /// Where images go, 0 for none (pbuffer, or not bound).
    target: Xid,
    gc: Gc,
    gc_target: Xid,
    pixels: Vec<u8>,
    shm: Option<ShmImage>,
}

impl Drop for GlxSurface {
    /// The context is freed: its X resources go with it.
    fn drop(&mut self) {
        let Some(x) = xlib::x() else { return };
        drop_shm(x, self.dpy, &mut self.shm);
        if !self.gc.is_null() {
            // SAFETY: the GC was made by `show` on this display, and is freed once, here.
            unsafe { (x.free_gc)(self.dpy, self.gc) };
        }
    }
}

/// What glXQueryContext reports, fixed when the context is made.
#[derive(Clone, Copy)]
pub struct GlxAttributes {
    config: &'static Config,
    render_type: i32,
    /// The share context's handle (0: none).
    share: usize,
}

/// A shared-memory image for XShmPutImage.
struct ShmImage {
    info: xlib::XShmSegmentInfo,
    width: u32,
    height: u32,
    /// An XShmPutImage was sent and not yet synced: the server may still be reading.
    pending: bool,
}

fn display_info(x: &Xlib, dpy: *mut Display) -> Option<&'static DisplayInfo> {
    if dpy.is_null() {
        return None;
    }
    if let Some(d) = registry().displays.iter().find(|d| d.0 == dpy as usize) {
        return Some(d.1);
    }
    let mut visuals = Vec::new();
    // SAFETY: `dpy` is the program's open display; XGetVisualInfo with an empty mask lists
    // every visual of every screen into an array freed with XFree.
    unsafe {
        let mut n: c_int = 0;
        let mut template: XVisualInfo = std::mem::zeroed();
        let list = (x.get_visual_info)(dpy, 0, &mut template, &mut n);
        if !list.is_null() {
            for v in std::slice::from_raw_parts(list, n.max(0) as usize) {
                let d = VisualDesc {
                    screen: v.screen,
                    visualid: v.visualid as u64,
                    depth: v.depth,
                    class: v.class,
                    red_mask: v.red_mask as u64,
                    green_mask: v.green_mask as u64,
                    blue_mask: v.blue_mask as u64,
                };
                if config::usable(&d) {
                    visuals.push(d);
                }
            }
            (x.free)(list.cast());
        }
    }
    // One visual per screen and depth (the lowest ID, normally the screen's default visual
    // for its depth) carries the configs; windows of the other visuals of the same layout are
    // accepted as they are. Depth 24 comes first, so a plain request gets a visual that
    // windows of the default depth use.
    visuals.sort_by_key(|v| (v.screen, v.depth != 24, v.depth, v.visualid));
    visuals.dedup_by_key(|v| (v.screen, v.depth));
    let configs = config::make_configs(&visuals).into_iter().map(|c| &*Box::leak(Box::new(c))).collect();
    let (mut opcode, mut event, mut error) = (0, 0, 0);
    // SAFETY: as above; the out-pointers are locals.
    let has_glx = unsafe { (x.query_extension)(dpy, c"GLX".as_ptr(), &mut opcode, &mut event, &mut error) } != 0;
    // SAFETY: as above.
    let shm = x.shm.as_ref().map(|s| unsafe { (s.query_extension)(dpy) } != 0).unwrap_or(false)
        && std::env::var_os("LUZ_NO_SHM").is_none();
    let info: &'static DisplayInfo = Box::leak(Box::new(DisplayInfo {
        configs,
        error_base: if has_glx { error } else { FALLBACK_ERROR_BASE },
        event_base: if has_glx { event } else { 0 },
        opcode: if has_glx { opcode as u8 } else { 0 },
        shm,
    }));
    let mut r = registry();
    if let Some(d) = r.displays.iter().find(|d| d.0 == dpy as usize) {
        return Some(d.1);
    }
    r.displays.push((dpy as usize, info));
    Some(info)
}

/// Xlib and the display's info, or None (no libX11, or a NULL display).
fn setup(dpy: *mut Display) -> Option<(&'static Xlib, &'static DisplayInfo)> {
    let x = xlib::x()?;
    Some((x, display_info(x, dpy)?))
}

/// Raises GLX error `code` (relative to the GLX error base).
fn glx_error(x: &Xlib, dpy: *mut Display, info: &DisplayInfo, code: u8, minor: u8, resource: Xid) {
    let e = (info.error_base + code as i32) as u8;
    xlib::raise(x, dpy, e, info.opcode, minor, resource);
}

/// Raises core X error `code` on behalf of a GLX request.
fn x_error(x: &Xlib, dpy: *mut Display, info: &DisplayInfo, code: u8, minor: u8, resource: Xid) {
    xlib::raise(x, dpy, code, info.opcode, minor, resource);
}

fn valid_config(info: &DisplayInfo, c: GlxFbConfig) -> Option<&'static Config> {
    info.configs.iter().copied().find(|k| std::ptr::eq(*k, c))
}

/// The context of a live GLX context handle (this thread's current one even if destroyed).
fn glx_context(c: GlxContext) -> Option<Arc<ContextCell>> {
    current::lookup(c as usize).filter(|cell| cell.info.glx.is_some())
}

fn valid_context(c: GlxContext) -> bool {
    glx_context(c).is_some()
}

/// Whether a drawable of visual layout (depth, class, masks) can take images of `c`.
fn compatible(c: &Config, depth: i32, class: i32, masks: [u64; 3]) -> bool {
    c.depth == depth && c.class == class && [c.red_mask, c.green_mask, c.blue_mask] == masks
}

/// What a drawable is, where its pixels go and how big it is now.
struct Resolved {
    kind: Kind,
    target: Xid,
    width: u32,
    height: u32,
    /// The config it was made with (GLX drawables), or None (a plain X window).
    config: Option<&'static Config>,
    layout: (i32, i32, [u64; 3]),
}

/// The size of X drawable `d`, or None if it does not exist.
fn geometry(x: &Xlib, dpy: *mut Display, d: Xid) -> Option<(u32, u32, i32)> {
    let (mut root, mut px, mut py, mut w, mut h, mut bw, mut depth) = (0, 0, 0, 0, 0, 0, 0);
    // SAFETY: the out-pointers are locals; an error is trapped, not sent to the program.
    let (ok, err) = xlib::trap(x, dpy, || unsafe {
        (x.get_geometry)(dpy, d, &mut root, &mut px, &mut py, &mut w, &mut h, &mut bw, &mut depth)
    });
    (ok != 0 && err == 0).then_some((w, h, depth as i32))
}

fn resolve(x: &Xlib, dpy: *mut Display, d: Xid) -> Option<Resolved> {
    if d == 0 {
        return None;
    }
    let rec = registry().drawables.iter().find(|r| r.dpy == dpy as usize && r.xid == d).copied();
    if let Some(r) = rec {
        let c = r.config;
        let layout = (c.depth, c.class, [c.red_mask, c.green_mask, c.blue_mask]);
        if r.kind == Kind::Pbuffer {
            return Some(Resolved {
                kind: r.kind,
                target: 0,
                width: r.width,
                height: r.height,
                config: Some(c),
                layout,
            });
        }
        let (w, h, _) = geometry(x, dpy, r.target)?;
        return Some(Resolved { kind: r.kind, target: r.target, width: w, height: h, config: Some(c), layout });
    }
    // SAFETY: `attrs` is a local the call fills; an error is trapped.
    let mut attrs: xlib::XWindowAttributes = unsafe { std::mem::zeroed() };
    let (ok, err) = xlib::trap(x, dpy, || unsafe { (x.get_window_attributes)(dpy, d, &mut attrs) });
    if ok == 0 || err != 0 || attrs.visual.is_null() {
        return None;
    }
    // SAFETY: Xlib filled in a pointer to one of the display's visuals.
    let v = unsafe { &*attrs.visual };
    let layout = (attrs.depth, v.class, [v.red_mask as u64, v.green_mask as u64, v.blue_mask as u64]);
    Some(Resolved {
        kind: Kind::Window,
        target: d,
        width: attrs.width.max(0) as u32,
        height: attrs.height.max(0) as u32,
        config: None,
        layout,
    })
}

/// glFlush / glFinish on a GLX context: show the front buffer when it is being drawn.
pub fn present(c: &mut GlContext) {
    let Surface::Glx(s) = &c.surface else { return };
    let front = matches!(c.engine.state.draw_buffer, gl::FRONT | gl::FRONT_LEFT | gl::FRONT_AND_BACK | gl::LEFT);
    if !s.config.double_buffered || front {
        show(c, ColorBufferId::Front);
        if !s_double(c) {
            follow_size(c);
        }
    }
}

fn s_double(c: &GlContext) -> bool {
    matches!(&c.surface, Surface::Glx(s) if s.config.double_buffered)
}

/// glViewport on a GLX window: as Mesa's xlib driver does, the drawable's size is checked there,
/// so a program that reshapes draws its next frame at the new size (not one frame late).
pub fn on_viewport(c: &mut GlContext) {
    if matches!(c.surface, Surface::Glx(_)) && !c.engine.in_begin_end() {
        follow_size(c);
    }
}

/// Re-reads the size of the bound drawable and resizes the default framebuffer to it.
fn follow_size(c: &mut GlContext) {
    let Some(x) = xlib::x() else { return };
    let Surface::Glx(s) = &c.surface else { return };
    if s.target == 0 {
        return;
    }
    let Some((w, h, _)) = geometry(x, s.dpy, s.target) else { return };
    let _ = c.engine.bind_drawable(w.max(1), h.max(1));
}

/// Puts colour buffer `which` on the bound X drawable (GL row 0 is the bottom row of the
/// image); for the back buffer (glXSwapBuffers) the front buffer then takes its contents.
fn show(c: &mut GlContext, which: ColorBufferId) {
    let Some(x) = xlib::x() else { return };
    let Surface::Glx(s) = &mut c.surface else { return };
    if s.target == 0 {
        return;
    }
    let Some(mut guard) = c.engine.framebuffer() else { return };
    guard.select_color(which);
    if which == ColorBufferId::Back {
        guard.copy_back_to_front();
    }
    let fb: &luz_fragment::Framebuffer = &guard;
    let (w, h) = (fb.width, fb.height);
    if w == 0 || h == 0 {
        return;
    }
    let dpy = s.dpy;
    let cfg = s.config;
    let user = user_format(cfg);
    if s.gc.is_null() || s.gc_target != s.target {
        // SAFETY: a GC made for the drawable (so of its depth), freed when replaced or at destroy.
        unsafe {
            if !s.gc.is_null() {
                (x.free_gc)(dpy, s.gc);
            }
            s.gc = (x.create_gc)(dpy, s.target, 0, std::ptr::null_mut());
        }
        s.gc_target = s.target;
        if s.gc.is_null() {
            return;
        }
    }
    let info = registry().displays.iter().find(|d| d.0 == dpy as usize).map(|d| d.1);
    let shm_ok = info.map(|i| i.shm).unwrap_or(false);
    let len = w as usize * h as usize * 4;
    if shm_ok {
        if s.shm.as_ref().map(|m| m.width != w || m.height != h).unwrap_or(true) {
            drop_shm(x, dpy, &mut s.shm);
            s.shm = make_shm(x, dpy, len, w, h);
            if s.shm.is_none() {
                if let Some(i) = info {
                    disable_shm(i);
                }
            }
        }
        if let Some(m) = &mut s.shm {
            if m.pending {
                // SAFETY: the display is open; after XSync the server has read the last image.
                unsafe { (x.sync)(dpy, 0) };
                m.pending = false;
            }
            // SAFETY: the segment holds `len` bytes and the server is done with the last image.
            let out = unsafe { std::slice::from_raw_parts_mut(m.info.shmaddr.cast::<u8>(), len) };
            if luz_fragment::export(fb, user, w as usize, false, out).is_err() {
                return;
            }
            let mut info = m.info.clone_raw();
            let mut img = image(cfg, w, h, m.info.shmaddr);
            img.obdata = (&mut info as *mut xlib::XShmSegmentInfo).cast();
            if let Some(shm) = &x.shm {
                // SAFETY: `img` describes the attached segment; the call completes at XSync.
                unsafe {
                    if (x.init_image)(&mut img) != 0 {
                        (shm.put_image)(dpy, s.target, s.gc, &mut img, 0, 0, 0, 0, w, h, 0);
                        (x.flush)(dpy);
                        m.pending = true;
                    }
                }
            }
            return;
        }
    }
    put_image(x, dpy, s.target, s.gc, cfg, fb, &mut s.pixels);
}

/// The image format of `cfg`'s visual (its red mask says where red goes).
fn user_format(cfg: &Config) -> luz_fragment::UserFormat {
    if cfg.red_mask == 0xff0000 {
        luz_fragment::UserFormat::Bgra8
    } else {
        luz_fragment::UserFormat::Rgba8
    }
}

/// Puts the selected colour buffer of `fb` on X drawable `target` with XPutImage, through
/// `pixels` (resized to the image).
fn put_image(x: &Xlib, dpy: *mut Display, target: Xid, gc: Gc, cfg: &Config, fb: &luz_fragment::Framebuffer, pixels: &mut Vec<u8>) {
    let (w, h) = (fb.width, fb.height);
    pixels.resize(w as usize * h as usize * 4, 0);
    if luz_fragment::export(fb, user_format(cfg), w as usize, false, pixels).is_err() {
        return;
    }
    let mut img = image(cfg, w, h, pixels.as_mut_ptr().cast());
    // SAFETY: `img` describes `pixels` (w x h 32-bit pixels, rows of 4w bytes); XInitImage
    // fills in its functions; it is never destroyed with XDestroyImage (Rust owns the data).
    unsafe {
        if (x.init_image)(&mut img) != 0 {
            (x.put_image)(dpy, target, gc, &mut img, 0, 0, 0, 0, w, h);
            (x.flush)(dpy);
        }
    }
}

impl xlib::XShmSegmentInfo {
    fn clone_raw(&self) -> xlib::XShmSegmentInfo {
        xlib::XShmSegmentInfo {
            shmseg: self.shmseg,
            shmid: self.shmid,
            shmaddr: self.shmaddr,
            read_only: self.read_only,
        }
    }
}

/// A ZPixmap XImage of 32-bit little-endian pixels over `data`.
fn image(c: &Config, w: u32, h: u32, data: *mut c_char) -> xlib::XImage {
    xlib::XImage {
        width: w as c_int,
        height: h as c_int,
        xoffset: 0,
        format: xlib::Z_PIXMAP,
        data,
        byte_order: xlib::LSB_FIRST,
        bitmap_unit: 32,
        bitmap_bit_order: xlib::LSB_FIRST,
        bitmap_pad: 32,
        depth: c.depth,
        bytes_per_line: (w * 4) as c_int,
        bits_per_pixel: 32,
        red_mask: c.red_mask as c_ulong,
        green_mask: c.green_mask as c_ulong,
        blue_mask: c.blue_mask as c_ulong,
        obdata: std::ptr::null_mut(),
        funcs: [std::ptr::null_mut(); 6],
    }
}

/// Turns MIT-SHM off for a display where attaching failed (a remote server).
fn disable_shm(info: &'static DisplayInfo) {
    let p = info as *const DisplayInfo as usize;
    let mut r = registry();
    if let Some(slot) = r.displays.iter_mut().find(|d| d.1 as *const DisplayInfo as usize == p) {
        let new: &'static DisplayInfo = Box::leak(Box::new(DisplayInfo {
            configs: info.configs.clone(),
            error_base: info.error_base,
            event_base: info.event_base,
            opcode: info.opcode,
            shm: false,
        }));
        slot.1 = new;
    }
}

fn make_shm(x: &Xlib, dpy: *mut Display, len: usize, w: u32, h: u32) -> Option<ShmImage> {
    let shm = x.shm.as_ref()?;
    // SAFETY: a private segment of `len` bytes, attached here and in the server; it is marked
    // for removal at once, so it goes away when both detach.
    unsafe {
        let id = xlib::shmget(xlib::IPC_PRIVATE, len, xlib::IPC_CREAT | 0o600);
        if id < 0 {
            return None;
        }
        let addr = xlib::shmat(id, std::ptr::null(), 0);
        if addr as isize == -1 {
            xlib::shmctl(id, xlib::IPC_RMID, std::ptr::null_mut());
            return None;
        }
        let mut info = xlib::XShmSegmentInfo { shmseg: 0, shmid: id, shmaddr: addr.cast(), read_only: 0 };
        let (ok, err) = xlib::trap(x, dpy, || (shm.attach)(dpy, &mut info));
        xlib::shmctl(id, xlib::IPC_RMID, std::ptr::null_mut());
        if ok == 0 || err != 0 {
            xlib::shmdt(addr);
            return None;
        }
        Some(ShmImage { info, width: w, height: h, pending: false })
    }
}

fn drop_shm(x: &Xlib, dpy: *mut Display, m: &mut Option<ShmImage>) {
    if let (Some(mut img), Some(shm)) = (m.take(), x.shm.as_ref()) {
        // SAFETY: the segment was attached by `make_shm`; the server is done with it after XSync.
        unsafe {
            (shm.detach)(dpy, &mut img.info);
            (x.sync)(dpy, 0);
            xlib::shmdt(img.info.shmaddr.cast());
        }
    }
}

/// The buffers of `drawable` for a context of `config`, `width` x `height`: the drawable's
/// own, resized if its size changed, or new ones (kept for the next context when none were
/// there or they were made for other buffers than the context's is then given its own).
fn drawable_buffers(
    dpy: *mut Display,
    drawable: Xid,
    glx_config: &'static Config,
    config: ContextConfig,
    width: u32,
    height: u32,
) -> luz::GlResult<luz::SharedFramebuffer> {
    let mut r = registry();
    let existing = r.buffers.iter().find(|b| b.dpy == dpy as usize && b.drawable == drawable);
    if let Some(b) = existing {
        if same_buffers(b.config, config) {
            let fb = b.fb.clone();
            drop(r);
            {
                let mut g = fb.lock();
                if g.width != width || g.height != height {
                    g.resize(width, height)?;
                }
            }
            return Ok(fb);
        }
    }
    let fresh = luz::SharedFramebuffer::new(luz_fragment::Framebuffer::with_buffers(
        width,
        height,
        config.color,
        config.depth_bits,
        config.stencil_bits,
        config.accum_bits,
        config.double_buffered,
    )?);
    if existing.is_none() {
        r.buffers.push(DrawableBuffers { dpy: dpy as usize, drawable, glx_config, config, fb: fresh.clone() });
    }
    Ok(fresh)
}

fn same_buffers(a: ContextConfig, b: ContextConfig) -> bool {
    (a.color, a.depth_bits, a.stencil_bits, a.accum_bits, a.double_buffered)
        == (b.color, b.depth_bits, b.stencil_bits, b.accum_bits, b.double_buffered)
}

/// Forgets the buffers of a destroyed drawable (contexts still bound to them keep them alive
/// until they are bound elsewhere).
fn forget_buffers(dpy: *mut Display, drawable: Xid) {
    registry().buffers.retain(|b| !(b.dpy == dpy as usize && b.drawable == drawable));
}

/// glXSwapBuffers of a drawable that is not the calling thread's current one (GLX 1.4 section
/// 3.3.10 allows it; no implicit glFlush then): if contexts drew into it, its back buffer is
/// shown with XPutImage and becomes the front, as for the bound drawable. A drawable no context
/// drew into has nothing to show.
fn swap_unbound(x: &Xlib, dpy: *mut Display, drawable: Xid, target: Xid) {
    let found = registry()
        .buffers
        .iter()
        .find(|b| b.dpy == dpy as usize && b.drawable == drawable)
        .map(|b| (b.fb.clone(), b.glx_config));
    let Some((shared, cfg)) = found else { return };
    if target == 0 || !cfg.double_buffered {
        return;
    }
    let mut fb = shared.lock();
    fb.select_color(ColorBufferId::Back);
    fb.copy_back_to_front();
    if fb.width == 0 || fb.height == 0 {
        return;
    }
    // SAFETY: a GC for the drawable (so of its depth), freed below.
    let gc = unsafe { (x.create_gc)(dpy, target, 0, std::ptr::null_mut()) };
    if gc.is_null() {
        return;
    }
    put_image(x, dpy, target, gc, cfg, &fb, &mut Vec::new());
    // SAFETY: the GC made above.
    unsafe { (x.free_gc)(dpy, gc) };
}

/// Releases this thread's current context: an implicit glFlush (GLX 1.4 section 3.3.7), then
/// it is no longer owned; a context destroyed while current is freed now.
fn release_current() -> bool {
    match current::swap_current(None) {
        Ok(old) => {
            crate::let_go(old);
            true
        }
        Err(_) => false,
    }
}

fn create_context(dpy: *mut Display, cfg: GlxFbConfig, render_type: i32, share: GlxContext, minor: u8) -> GlxContext {
    let Some((x, info)) = setup(dpy) else { return std::ptr::null_mut() };
    let Some(c) = valid_config(info, cfg) else {
        glx_error(x, dpy, info, GLX_BAD_FBCONFIG_ERR, minor, 0);
        return std::ptr::null_mut();
    };
    if render_type as u32 != gl::GLX_RGBA_TYPE {
        let code = if render_type as u32 == gl::GLX_COLOR_INDEX_TYPE { xlib::BAD_MATCH } else { xlib::BAD_VALUE };
        x_error(x, dpy, info, code, minor, render_type as Xid);
        return std::ptr::null_mut();
    }
    let share_group = if share.is_null() {
        None
    } else if let Some(s) = glx_context(share) {
        Some(s.info.share_group.clone())
    } else {
        glx_error(x, dpy, info, GLX_BAD_CONTEXT_ERR, minor, share as Xid);
        return std::ptr::null_mut();
    };
    let config = ContextConfig {
        color: ColorFormat::Rgba8,
        depth_bits: c.depth_bits as u32,
        stencil_bits: c.stencil_bits as u32,
        accum_bits: c.accum_bits as u32,
        double_buffered: c.double_buffered,
    };
    let engine = Context::new(config, share_group.as_ref());
    let info = ContextInfo {
        share_group: engine.share_group(),
        glx: Some(GlxAttributes { config: c, render_type, share: share as usize }),
    };
    let ctx = GlContext {
        engine,
        surface: Surface::Glx(GlxSurface {
            dpy,
            config: c,
            draw: 0,
            read: 0,
            target: 0,
            gc: std::ptr::null_mut(),
            gc_target: 0,
            pixels: Vec::new(),
            shm: None,
        }),
        osmesa_format: 0,
        select: Default::default(),
    };
    current::register(ctx, info) as GlxContext
}

/// The config a visual stands for: the one luz returned this XVisualInfo for, else the last
/// one chosen for its visual ID, else the visual's first (double-buffered, depth 24, stencil 8).
fn config_for_visual(info: &DisplayInfo, vis: *const XVisualInfo) -> Option<&'static Config> {
    // SAFETY: the program passes an XVisualInfo (from glXChooseVisual or XGetVisualInfo).
    let v = unsafe { vis.as_ref() }?;
    let id = v.visualid as u64;
    let r = registry();
    if let Some(e) = r.visuals.iter().rev().find(|e| e.0 == vis as usize && e.1 == id) {
        return Some(e.2);
    }
    if let Some(e) = r.visuals.iter().rev().find(|e| e.1 == id) {
        return Some(e.2);
    }
    let masks = [v.red_mask as u64, v.green_mask as u64, v.blue_mask as u64];
    info.configs.iter().copied().find(|c| c.visualid == id).or_else(|| {
        info.configs.iter().copied().find(|c| c.screen == v.screen && compatible(c, v.depth, v.class, masks))
    })
}

/// An XVisualInfo for config `c` from XGetVisualInfo (freed by the program with XFree).
fn visual_info(x: &Xlib, dpy: *mut Display, c: &'static Config) -> *mut XVisualInfo {
    // SAFETY: a template for one visual of one screen; Xlib allocates the answer.
    let p = unsafe {
        let mut t: XVisualInfo = std::mem::zeroed();
        t.visualid = c.visualid as c_ulong;
        t.screen = c.screen;
        let mut n = 0;
        (x.get_visual_info)(dpy, xlib::VISUAL_ID_MASK | xlib::VISUAL_SCREEN_MASK, &mut t, &mut n)
    };
    if !p.is_null() {
        let mut r = registry();
        if r.visuals.len() > 4096 {
            r.visuals.drain(..2048);
        }
        r.visuals.push((p as usize, c.visualid, c));
    }
    p
}

/// Reads a None-terminated attribute list of at most 1024 entries.
fn read_list(list: *const c_int) -> Vec<i32> {
    let mut v = Vec::new();
    if list.is_null() {
        return v;
    }
    for i in 0..1024 {
        // SAFETY: the list ends with None (0); it is read up to that (or 1024 entries).
        let a = unsafe { list.add(i).read() };
        if a == 0 {
            break;
        }
        v.push(a);
    }
    v
}

/// For glXChooseFBConfig: pairs, so the terminator is only looked for at even positions.
fn read_pairs(list: *const c_int) -> Vec<i32> {
    let mut v = Vec::new();
    if list.is_null() {
        return v;
    }
    for i in 0..512 {
        // SAFETY: pairs ended by None at an attribute position.
        let a = unsafe { list.add(2 * i).read() };
        if a == 0 {
            break;
        }
        // SAFETY: as above: every attribute has a value.
        let b = unsafe { list.add(2 * i + 1).read() };
        v.push(a);
        v.push(b);
    }
    v
}

/// Writes `v` to `p` when `p` is not NULL.
///
/// # Safety
/// `p` is NULL or points to room for one `T` (an out-parameter of the program's).
unsafe fn put<T>(p: *mut T, v: T) {
    if !p.is_null() {
        // SAFETY: as the caller promises.
        unsafe { p.write(v) };
    }
}

/// A malloc'ed array of `v` (freed by the program with XFree, which is free()).
fn malloc_array<T: Copy>(v: &[T]) -> *mut T {
    if v.is_empty() {
        return std::ptr::null_mut();
    }
    // SAFETY: malloc of the exact size; every element is written before the pointer escapes.
    unsafe {
        let p = xlib::malloc(std::mem::size_of_val(v)).cast::<T>();
        if !p.is_null() {
            std::ptr::copy_nonoverlapping(v.as_ptr(), p, v.len());
        }
        p
    }
}

// ---- Initialisation and strings (GLX 1.4 section 3.3.1) ----

#[no_mangle]
pub extern "C" fn glXQueryExtension(dpy: *mut Display, error_base: *mut c_int, event_base: *mut c_int) -> c_int {
    guard(0, || {
        let Some((_, info)) = setup(dpy) else { return 0 };
        // SAFETY: an out-parameter of the program's: NULL or room for one value.
        unsafe { put(error_base, info.error_base) };
        // SAFETY: an out-parameter of the program's: NULL or room for one value.
        unsafe { put(event_base, info.event_base) };
        1
    })
}

#[no_mangle]
pub extern "C" fn glXQueryVersion(dpy: *mut Display, major: *mut c_int, minor: *mut c_int) -> c_int {
    guard(0, || {
        if setup(dpy).is_none() {
            return 0;
        }
        // SAFETY: an out-parameter of the program's: NULL or room for one value.
        unsafe { put(major, 1) };
        // SAFETY: an out-parameter of the program's: NULL or room for one value.
        unsafe { put(minor, 4) };
        1
    })
}

#[no_mangle]
pub extern "C" fn glXQueryExtensionsString(dpy: *mut Display, _screen: c_int) -> *const c_char {
    guard(std::ptr::null(), || if setup(dpy).is_some() { EXTENSIONS.as_ptr() } else { std::ptr::null() })
}

fn string(name: c_int) -> *const c_char {
    match name as u32 {
        gl::GLX_VENDOR => VENDOR.as_ptr(),
        gl::GLX_VERSION => VERSION.as_ptr(),
        gl::GLX_EXTENSIONS => EXTENSIONS.as_ptr(),
        _ => std::ptr::null(),
    }
}

#[no_mangle]
pub extern "C" fn glXQueryServerString(dpy: *mut Display, _screen: c_int, name: c_int) -> *const c_char {
    guard(std::ptr::null(), || if setup(dpy).is_some() { string(name) } else { std::ptr::null() })
}

#[no_mangle]
pub extern "C" fn glXGetClientString(_dpy: *mut Display, name: c_int) -> *const c_char {
    string(name)
}

// ---- Configurations and visuals (sections 3.3.3, 3.4.1) ----

#[no_mangle]
pub extern "C" fn glXGetFBConfigs(dpy: *mut Display, screen: c_int, nelements: *mut c_int) -> *mut GlxFbConfig {
    guard(std::ptr::null_mut(), || {
        // SAFETY: an out-parameter of the program's: NULL or room for one value.
        unsafe { put(nelements, 0) };
        let Some((_, info)) = setup(dpy) else { return std::ptr::null_mut() };
        let v: Vec<GlxFbConfig> =
            info.configs.iter().filter(|c| c.screen == screen).map(|c| *c as GlxFbConfig).collect();
        let p = malloc_array(&v);
        if !p.is_null() {
            // SAFETY: an out-parameter of the program's: NULL or room for one value.
            unsafe { put(nelements, v.len() as c_int) };
        }
        p
    })
}

#[no_mangle]
pub extern "C" fn glXChooseFBConfig(
    dpy: *mut Display,
    screen: c_int,
    attribs: *const c_int,
    nelements: *mut c_int,
) -> *mut GlxFbConfig {
    guard(std::ptr::null_mut(), || {
        // SAFETY: an out-parameter of the program's: NULL or room for one value.
        unsafe { put(nelements, 0) };
        let Some((_, info)) = setup(dpy) else { return std::ptr::null_mut() };
        let Ok(req) = Request::from_fbconfig_list(&read_pairs(attribs)) else { return std::ptr::null_mut() };
        let all: Vec<Config> = info.configs.iter().filter(|c| c.screen == screen).map(|c| (*c).clone()).collect();
        let chosen: Vec<GlxFbConfig> = req
            .choose(&all)
            .into_iter()
            .filter_map(|c| info.configs.iter().find(|k| k.id == c.id).map(|k| *k as GlxFbConfig))
            .collect();
        let p = malloc_array(&chosen);
        if !p.is_null() {
            // SAFETY: an out-parameter of the program's: NULL or room for one value.
            unsafe { put(nelements, chosen.len() as c_int) };
        }
        p
    })
}

#[no_mangle]
pub extern "C" fn glXGetFBConfigAttrib(
    dpy: *mut Display,
    cfg: GlxFbConfig,
    attribute: c_int,
    value: *mut c_int,
) -> c_int {
    guard(gl::GLX_BAD_ATTRIBUTE as c_int, || {
        let Some((_, info)) = setup(dpy) else { return gl::GLX_NO_EXTENSION as c_int };
        let Some(c) = valid_config(info, cfg) else { return gl::GLX_BAD_ATTRIBUTE as c_int };
        match c.attrib(attribute as u32) {
            Some(v) => {
                // SAFETY: an out-parameter of the program's: NULL or room for one value.
                unsafe { put(value, v) };
                0
            }
            None => gl::GLX_BAD_ATTRIBUTE as c_int,
        }
    })
}

#[no_mangle]
pub extern "C" fn glXGetVisualFromFBConfig(dpy: *mut Display, cfg: GlxFbConfig) -> *mut XVisualInfo {
    guard(std::ptr::null_mut(), || {
        let Some((x, info)) = setup(dpy) else { return std::ptr::null_mut() };
        let Some(c) = valid_config(info, cfg) else { return std::ptr::null_mut() };
        visual_info(x, dpy, c)
    })
}

#[no_mangle]
pub extern "C" fn glXChooseVisual(dpy: *mut Display, screen: c_int, attribs: *mut c_int) -> *mut XVisualInfo {
    guard(std::ptr::null_mut(), || {
        let Some((x, info)) = setup(dpy) else { return std::ptr::null_mut() };
        let Ok(Some(req)) = Request::from_visual_list(&read_list(attribs)) else { return std::ptr::null_mut() };
        let all: Vec<Config> = info.configs.iter().filter(|c| c.screen == screen).map(|c| (*c).clone()).collect();
        let Some(best) = req.choose(&all).first().map(|c| c.id) else { return std::ptr::null_mut() };
        let Some(c) = info.configs.iter().copied().find(|k| k.id == best) else { return std::ptr::null_mut() };
        visual_info(x, dpy, c)
    })
}

#[no_mangle]
pub extern "C" fn glXGetConfig(dpy: *mut Display, vis: *mut XVisualInfo, attrib: c_int, value: *mut c_int) -> c_int {
    guard(gl::GLX_BAD_VISUAL as c_int, || {
        let Some((_, info)) = setup(dpy) else { return gl::GLX_NO_EXTENSION as c_int };
        if vis.is_null() {
            return gl::GLX_BAD_VISUAL as c_int;
        }
        let Some(c) = config_for_visual(info, vis) else {
            if attrib as u32 == gl::GLX_USE_GL {
                // SAFETY: an out-parameter of the program's: NULL or room for one value.
                unsafe { put(value, 0) };
                return 0;
            }
            return gl::GLX_BAD_VISUAL as c_int;
        };
        match c.visual_attrib(attrib as u32) {
            Some(v) => {
                // SAFETY: an out-parameter of the program's: NULL or room for one value.
                unsafe { put(value, v) };
                0
            }
            None => gl::GLX_BAD_ATTRIBUTE as c_int,
        }
    })
}

// ---- Contexts (section 3.3.7) ----

#[no_mangle]
pub extern "C" fn glXCreateContext(
    dpy: *mut Display,
    vis: *mut XVisualInfo,
    share: GlxContext,
    _direct: c_int,
) -> GlxContext {
    guard(std::ptr::null_mut(), || {
        let Some((x, info)) = setup(dpy) else { return std::ptr::null_mut() };
        let Some(c) = config_for_visual(info, vis) else {
            let id = unsafe_visualid(vis);
            x_error(x, dpy, info, xlib::BAD_VALUE, X_CREATE_CONTEXT, id);
            return std::ptr::null_mut();
        };
        create_context(dpy, c, gl::GLX_RGBA_TYPE as i32, share, X_CREATE_CONTEXT)
    })
}

fn unsafe_visualid(vis: *const XVisualInfo) -> Xid {
    // SAFETY: a non-null XVisualInfo from the program.
    unsafe { vis.as_ref() }.map(|v| v.visualid).unwrap_or(0)
}

#[no_mangle]
pub extern "C" fn glXCreateNewContext(
    dpy: *mut Display,
    cfg: GlxFbConfig,
    render_type: c_int,
    share: GlxContext,
    _direct: c_int,
) -> GlxContext {
    guard(std::ptr::null_mut(), || create_context(dpy, cfg, render_type, share, X_CREATE_NEW_CONTEXT))
}

#[no_mangle]
pub extern "C" fn glXDestroyContext(dpy: *mut Display, ctx: GlxContext) {
    guard((), || {
        let Some((x, info)) = setup(dpy) else { return };
        // A context current somewhere stays usable by that thread (making it current again
        // included, as in Mesa) and is freed when released (section 3.3.7); destroying it
        // again meanwhile changes nothing.
        if !valid_context(ctx) || current::destroy(ctx as usize) == current::Destroyed::Unknown {
            glx_error(x, dpy, info, GLX_BAD_CONTEXT_ERR, X_DESTROY_CONTEXT, ctx as Xid);
        }
    })
}

/// glXCopyContext: `dst` must be current to no thread (BadAccess). A `src` current to another
/// thread cannot be read while that thread draws with it: BadAccess too, where the GLX spec
/// leaves the copy racing with that thread.
#[no_mangle]
pub extern "C" fn glXCopyContext(dpy: *mut Display, src: GlxContext, dst: GlxContext, mask: c_ulong) {
    guard((), || {
        let Some((x, info)) = setup(dpy) else { return };
        let (Some(src_cell), Some(dst_cell)) = (glx_context(src), glx_context(dst)) else {
            let bad = if valid_context(src) { dst } else { src };
            glx_error(x, dpy, info, GLX_BAD_CONTEXT_ERR, X_COPY_CONTEXT, bad as Xid);
            return;
        };
        if src == dst {
            x_error(x, dpy, info, xlib::BAD_MATCH, X_COPY_CONTEXT, 0);
            return;
        }
        let mine = current::current_handle();
        let copied = if dst as usize == mine {
            None
        } else if src as usize == mine {
            dst_cell.take_briefly().and_then(|mut d| {
                current::with_current(|s| d.context().engine.copy_state_from(&s.context().engine, mask as u32))
            })
        } else {
            // Both held briefly, the lower address first, so that two copies never wait on
            // each other.
            let (first, second) = if (src as usize) < (dst as usize) { (&src_cell, &dst_cell) } else { (&dst_cell, &src_cell) };
            first.take_briefly().and_then(|a| second.take_briefly().map(|b| (a, b))).map(|(a, b)| {
                let (mut s, mut d) = if (src as usize) < (dst as usize) { (a, b) } else { (b, a) };
                d.context().engine.copy_state_from(&s.context().engine, mask as u32);
            })
        };
        if copied.is_none() {
            x_error(x, dpy, info, xlib::BAD_ACCESS, X_COPY_CONTEXT, 0);
        }
    })
}

#[no_mangle]
pub extern "C" fn glXIsDirect(dpy: *mut Display, ctx: GlxContext) -> c_int {
    guard(0, || {
        let Some((x, info)) = setup(dpy) else { return 0 };
        if !valid_context(ctx) {
            glx_error(x, dpy, info, GLX_BAD_CONTEXT_ERR, X_IS_DIRECT, ctx as Xid);
            return 0;
        }
        1
    })
}

#[no_mangle]
pub extern "C" fn glXMakeCurrent(dpy: *mut Display, drawable: Xid, ctx: GlxContext) -> c_int {
    guard(0, || make_current(dpy, drawable, drawable, ctx, X_MAKE_CURRENT))
}

#[no_mangle]
pub extern "C" fn glXMakeContextCurrent(dpy: *mut Display, draw: Xid, read: Xid, ctx: GlxContext) -> c_int {
    guard(0, || make_current(dpy, draw, read, ctx, X_MAKE_CONTEXT_CURRENT))
}

fn make_current(dpy: *mut Display, draw: Xid, read: Xid, ctx: GlxContext, minor: u8) -> c_int {
    let Some((x, info)) = setup(dpy) else { return 0 };
    if ctx.is_null() {
        if draw != 0 || read != 0 {
            x_error(x, dpy, info, xlib::BAD_MATCH, minor, draw);
            return 0;
        }
        return release_current() as c_int;
    }
    let Some(cell) = glx_context(ctx) else {
        glx_error(x, dpy, info, GLX_BAD_CONTEXT_ERR, minor, ctx as Xid);
        return 0;
    };
    let again = ctx as usize == current::current_handle();
    // This thread's current context is rebound in place; another is taken by compare-exchange,
    // which fails while another thread has it current.
    let taken = if again { None } else { cell.take() };
    if !again && taken.is_none() {
        x_error(x, dpy, info, xlib::BAD_ACCESS, minor, ctx as Xid);
        return 0;
    }
    if draw == 0 || read == 0 {
        x_error(x, dpy, info, xlib::BAD_MATCH, minor, draw);
        return 0;
    }
    let Some(cfg) = cell.info.glx.map(|g| g.config) else { return 0 };
    let mut bound = None;
    let mut read_size = (0, 0);
    for d in [draw, read] {
        let Some(r) = resolve(x, dpy, d) else {
            glx_error(x, dpy, info, GLX_BAD_DRAWABLE_ERR, minor, d);
            return 0;
        };
        let (depth, class, masks) = r.layout;
        let same_screen = r.config.map(|k| k.screen == cfg.screen).unwrap_or(true);
        if !compatible(cfg, depth, class, masks) || !same_screen {
            x_error(x, dpy, info, xlib::BAD_MATCH, minor, d);
            return 0;
        }
        if d == read {
            read_size = (r.width.max(1), r.height.max(1));
        }
        if d == draw {
            bound = Some(r);
        }
    }
    let Some(r) = bound else { return 0 };
    let target = BindTarget { dpy, draw, read, read_size, resolved: r };
    match taken {
        None => current::with_current(|o| bind(x, info, o, &target, minor)).unwrap_or(false) as c_int,
        Some(mut owner) => {
            // The old context lets go first (its implicit flush shows its image).
            if !release_current() || !bind(x, info, &mut owner, &target, minor) {
                return 0;
            }
            current::swap_current(Some(owner)).is_ok() as c_int
        }
    }
}

/// The drawables a make-current binds.
struct BindTarget {
    dpy: *mut Display,
    draw: Xid,
    read: Xid,
    read_size: (u32, u32),
    resolved: Resolved,
}

/// Binds the context of `owner` to the drawables' buffers; false (BadAlloc raised) when they
/// cannot be made.
fn bind(x: &Xlib, info: &DisplayInfo, owner: &mut Owner, t: &BindTarget, minor: u8) -> bool {
    let c = owner.context();
    let Surface::Glx(s) = &c.surface else { return false };
    let cfg = s.config;
    let r = &t.resolved;
    // The context draws into the drawable's buffers, shared with every context bound to it.
    match drawable_buffers(t.dpy, t.draw, cfg, c.engine.config(), r.width.max(1), r.height.max(1)) {
        Ok(fb) => c.engine.bind_framebuffer(fb),
        Err(_) => {
            x_error(x, t.dpy, info, xlib::BAD_ALLOC, minor, t.draw);
            return false;
        }
    }
    // A read drawable of its own (glXMakeContextCurrent): pixels are read from its buffers.
    let read_fb = if t.read == t.draw {
        None
    } else {
        match drawable_buffers(t.dpy, t.read, cfg, c.engine.config(), t.read_size.0, t.read_size.1) {
            Ok(fb) => Some(fb),
            Err(_) => {
                x_error(x, t.dpy, info, xlib::BAD_ALLOC, minor, t.read);
                return false;
            }
        }
    };
    c.engine.bind_read_framebuffer(read_fb);
    let Surface::Glx(s) = &mut c.surface else { return false };
    s.dpy = t.dpy;
    s.draw = t.draw;
    s.read = t.read;
    s.target = if r.kind == Kind::Pbuffer { 0 } else { r.target };
    true
}

/// What the current GLX context is bound to, copied out of it.
#[derive(Clone, Copy)]
pub(crate) struct CurrentGlx {
    pub dpy: *mut Display,
    pub screen: c_int,
    draw: Xid,
    read: Xid,
}

/// The current context's binding, if the current context is a GLX one.
pub(crate) fn current_glx() -> Option<CurrentGlx> {
    current::with_current(|o| match &o.context().surface {
        Surface::Glx(s) => Some(CurrentGlx { dpy: s.dpy, screen: s.config.screen, draw: s.draw, read: s.read }),
        _ => None,
    })
    .flatten()
}

#[no_mangle]
pub extern "C" fn glXGetCurrentContext() -> GlxContext {
    if current_glx().is_some() {
        current::current_handle() as GlxContext
    } else {
        std::ptr::null_mut()
    }
}

#[no_mangle]
pub extern "C" fn glXGetCurrentDrawable() -> Xid {
    current_glx().map(|s| s.draw).unwrap_or(0)
}

#[no_mangle]
pub extern "C" fn glXGetCurrentReadDrawable() -> Xid {
    current_glx().map(|s| s.read).unwrap_or(0)
}

#[no_mangle]
pub extern "C" fn glXGetCurrentDisplay() -> *mut Display {
    current_glx().map(|s| s.dpy).unwrap_or(std::ptr::null_mut())
}

#[no_mangle]
pub extern "C" fn glXQueryContext(dpy: *mut Display, ctx: GlxContext, attribute: c_int, value: *mut c_int) -> c_int {
    guard(gl::GLX_BAD_CONTEXT as c_int, || {
        let Some((x, info)) = setup(dpy) else { return gl::GLX_NO_EXTENSION as c_int };
        let Some(s) = glx_context(ctx).and_then(|c| c.info.glx) else {
            glx_error(x, dpy, info, GLX_BAD_CONTEXT_ERR, X_QUERY_CONTEXT, ctx as Xid);
            return gl::GLX_BAD_CONTEXT as c_int;
        };
        let v = match attribute as u32 {
            gl::GLX_FBCONFIG_ID => s.config.id,
            gl::GLX_RENDER_TYPE => s.render_type,
            gl::GLX_SCREEN => s.config.screen,
            gl::GLX_SHARE_CONTEXT_EXT => s.share as c_int,
            gl::GLX_VISUAL_ID_EXT => s.config.visualid as c_int,
            _ => return gl::GLX_BAD_ATTRIBUTE as c_int,
        };
        // SAFETY: an out-parameter of the program's: NULL or room for one value.
        unsafe { put(value, v) };
        0
    })
}

// ---- Drawables (sections 3.3.4–3.3.6, 3.3.8) ----

fn add_drawable(rec: DrawableRec) {
    let mut r = registry();
    r.drawables.retain(|d| !(d.dpy == rec.dpy && d.xid == rec.xid));
    r.drawables.push(rec);
}

fn take_drawable(dpy: *mut Display, xid: Xid, kind: Kind) -> Option<DrawableRec> {
    let mut r = registry();
    let i = r.drawables.iter().position(|d| d.dpy == dpy as usize && d.xid == xid && d.kind == kind)?;
    r.event_masks.retain(|e| !(e.0 == dpy as usize && e.1 == xid));
    Some(r.drawables.remove(i))
}

/// A fresh XID for a GLX drawable: a 1x1 pixmap of the config's depth (Mesa's xlib driver
/// reused the X drawable's ID, but several GLX pixmaps may share one X pixmap, and a GLX window
/// must outlive its X window as an ID that then gives GLXBadWindow). 0 if the server refuses.
fn new_xid(x: &Xlib, dpy: *mut Display, c: &Config) -> Xid {
    // SAFETY: the root window of the config's screen and a depth that screen supports.
    unsafe {
        let root = (x.root_window)(dpy, c.screen);
        (x.create_pixmap)(dpy, root, 1, 1, c.depth as c_uint)
    }
}

fn free_xid(x: &Xlib, dpy: *mut Display, xid: Xid) {
    // SAFETY: a pixmap made by `new_xid` on this display, freed once.
    unsafe { (x.free_pixmap)(dpy, xid) };
}

/// Unbinds the current context from `xid` if it is bound to it (a destroyed drawable).
fn forget_current_drawable(dpy: *mut Display, xid: Xid) {
    forget_buffers(dpy, xid);
    current::with_current(|o| {
        if let Surface::Glx(s) = &mut o.context().surface {
            if s.dpy == dpy && (s.draw == xid || s.read == xid) {
                s.target = 0;
            }
        }
    });
}

#[no_mangle]
pub extern "C" fn glXCreateWindow(dpy: *mut Display, cfg: GlxFbConfig, win: Xid, _attribs: *const c_int) -> Xid {
    guard(0, || {
        let Some((x, info)) = setup(dpy) else { return 0 };
        let Some(c) = valid_config(info, cfg) else {
            glx_error(x, dpy, info, GLX_BAD_FBCONFIG_ERR, X_CREATE_WINDOW, 0);
            return 0;
        };
        let Some(r) = resolve(x, dpy, win).filter(|r| r.kind == Kind::Window && r.config.is_none()) else {
            x_error(x, dpy, info, 3, X_CREATE_WINDOW, win);
            return 0;
        };
        let (depth, class, masks) = r.layout;
        if !compatible(c, depth, class, masks) {
            x_error(x, dpy, info, xlib::BAD_MATCH, X_CREATE_WINDOW, win);
            return 0;
        }
        let xid = new_xid(x, dpy, c);
        if xid == 0 {
            x_error(x, dpy, info, xlib::BAD_ALLOC, X_CREATE_WINDOW, win);
            return 0;
        }
        add_drawable(DrawableRec {
            dpy: dpy as usize,
            xid,
            kind: Kind::Window,
            config: c,
            target: win,
            width: r.width,
            height: r.height,
            largest: false,
            preserved: true,
        });
        xid
    })
}

#[no_mangle]
pub extern "C" fn glXDestroyWindow(dpy: *mut Display, win: Xid) {
    guard((), || {
        let Some((x, info)) = setup(dpy) else { return };
        let Some(rec) = take_drawable(dpy, win, Kind::Window) else {
            glx_error(x, dpy, info, GLX_BAD_WINDOW_ERR, X_DESTROY_WINDOW, win);
            return;
        };
        forget_current_drawable(dpy, win);
        free_xid(x, dpy, win);
        // The X window went first: the GLX window went with it (GLX 1.4 section 3.3.5).
        if geometry(x, dpy, rec.target).is_none() {
            glx_error(x, dpy, info, GLX_BAD_WINDOW_ERR, X_DESTROY_WINDOW, win);
        }
    })
}

fn create_pixmap(dpy: *mut Display, c: &'static Config, pixmap: Xid, minor: u8) -> Xid {
    let Some((x, info)) = setup(dpy) else { return 0 };
    let Some((w, h, depth)) = geometry(x, dpy, pixmap) else {
        x_error(x, dpy, info, 4, minor, pixmap);
        return 0;
    };
    if depth != c.depth {
        x_error(x, dpy, info, xlib::BAD_MATCH, minor, pixmap);
        return 0;
    }
    let xid = new_xid(x, dpy, c);
    if xid == 0 {
        x_error(x, dpy, info, xlib::BAD_ALLOC, minor, pixmap);
        return 0;
    }
    add_drawable(DrawableRec {
        dpy: dpy as usize,
        xid,
        kind: Kind::Pixmap,
        config: c,
        target: pixmap,
        width: w,
        height: h,
        largest: false,
        preserved: true,
    });
    xid
}

#[no_mangle]
pub extern "C" fn glXCreatePixmap(dpy: *mut Display, cfg: GlxFbConfig, pixmap: Xid, _attribs: *const c_int) -> Xid {
    guard(0, || {
        let Some((x, info)) = setup(dpy) else { return 0 };
        let Some(c) = valid_config(info, cfg) else {
            glx_error(x, dpy, info, GLX_BAD_FBCONFIG_ERR, X_CREATE_PIXMAP, 0);
            return 0;
        };
        create_pixmap(dpy, c, pixmap, X_CREATE_PIXMAP)
    })
}

#[no_mangle]
pub extern "C" fn glXCreateGLXPixmap(dpy: *mut Display, vis: *mut XVisualInfo, pixmap: Xid) -> Xid {
    guard(0, || {
        let Some((x, info)) = setup(dpy) else { return 0 };
        let Some(c) = config_for_visual(info, vis) else {
            x_error(x, dpy, info, xlib::BAD_VALUE, X_CREATE_GLX_PIXMAP, unsafe_visualid(vis));
            return 0;
        };
        create_pixmap(dpy, c, pixmap, X_CREATE_GLX_PIXMAP)
    })
}

fn destroy_pixmap(dpy: *mut Display, pixmap: Xid, minor: u8) {
    let Some((x, info)) = setup(dpy) else { return };
    if take_drawable(dpy, pixmap, Kind::Pixmap).is_none() {
        glx_error(x, dpy, info, GLX_BAD_PIXMAP_ERR, minor, pixmap);
        return;
    }
    forget_current_drawable(dpy, pixmap);
    free_xid(x, dpy, pixmap);
}

#[no_mangle]
pub extern "C" fn glXDestroyPixmap(dpy: *mut Display, pixmap: Xid) {
    guard((), || destroy_pixmap(dpy, pixmap, X_DESTROY_PIXMAP))
}

#[no_mangle]
pub extern "C" fn glXDestroyGLXPixmap(dpy: *mut Display, pixmap: Xid) {
    guard((), || destroy_pixmap(dpy, pixmap, X_DESTROY_GLX_PIXMAP))
}

#[no_mangle]
pub extern "C" fn glXCreatePbuffer(dpy: *mut Display, cfg: GlxFbConfig, attribs: *const c_int) -> Xid {
    guard(0, || {
        let Some((x, info)) = setup(dpy) else { return 0 };
        let Some(c) = valid_config(info, cfg) else {
            glx_error(x, dpy, info, GLX_BAD_FBCONFIG_ERR, X_CREATE_PBUFFER, 0);
            return 0;
        };
        let (mut w, mut h, mut largest, mut preserved) = (0, 0, false, true);
        for p in read_pairs(attribs).chunks(2) {
            match p[0] as u32 {
                gl::GLX_PBUFFER_WIDTH => w = p[1],
                gl::GLX_PBUFFER_HEIGHT => h = p[1],
                gl::GLX_LARGEST_PBUFFER => largest = p[1] != 0,
                gl::GLX_PRESERVED_CONTENTS => preserved = p[1] != 0,
                _ => {
                    x_error(x, dpy, info, xlib::BAD_VALUE, X_CREATE_PBUFFER, p[0] as Xid);
                    return 0;
                }
            }
        }
        if w < 0 || h < 0 {
            x_error(x, dpy, info, xlib::BAD_VALUE, X_CREATE_PBUFFER, 0);
            return 0;
        }
        let max = config::MAX_PBUFFER;
        if w > max || h > max {
            if !largest {
                x_error(x, dpy, info, xlib::BAD_ALLOC, X_CREATE_PBUFFER, 0);
                return 0;
            }
            w = w.min(max);
            h = h.min(max);
        }
        let xid = new_xid(x, dpy, c);
        if xid == 0 {
            x_error(x, dpy, info, xlib::BAD_ALLOC, X_CREATE_PBUFFER, 0);
            return 0;
        }
        add_drawable(DrawableRec {
            dpy: dpy as usize,
            xid,
            kind: Kind::Pbuffer,
            config: c,
            target: 0,
            width: w as u32,
            height: h as u32,
            largest,
            preserved,
        });
        xid
    })
}

#[no_mangle]
pub extern "C" fn glXDestroyPbuffer(dpy: *mut Display, pbuf: Xid) {
    guard((), || {
        let Some((x, info)) = setup(dpy) else { return };
        if take_drawable(dpy, pbuf, Kind::Pbuffer).is_none() {
            glx_error(x, dpy, info, GLX_BAD_PBUFFER_ERR, X_DESTROY_PBUFFER, pbuf);
            return;
        }
        forget_current_drawable(dpy, pbuf);
        free_xid(x, dpy, pbuf);
    })
}

#[no_mangle]
pub unsafe extern "C" fn glXQueryDrawable(dpy: *mut Display, draw: Xid, attribute: c_int, value: *mut c_uint) {
    guard((), || {
        let Some((x, info)) = setup(dpy) else { return };
        let Some(r) = resolve(x, dpy, draw) else {
            glx_error(x, dpy, info, GLX_BAD_DRAWABLE_ERR, X_GET_DRAWABLE_ATTRIBUTES, draw);
            return;
        };
        let rec = registry().drawables.iter().find(|d| d.dpy == dpy as usize && d.xid == draw).copied();
        let cfg = r.config.or_else(|| {
            let (depth, class, masks) = r.layout;
            info.configs.iter().copied().find(|c| compatible(c, depth, class, masks))
        });
        let v: u32 = match attribute as u32 {
            gl::GLX_WIDTH => r.width,
            gl::GLX_HEIGHT => r.height,
            gl::GLX_PRESERVED_CONTENTS => rec.map(|d| d.preserved).unwrap_or(true) as u32,
            gl::GLX_LARGEST_PBUFFER => rec.map(|d| d.largest).unwrap_or(false) as u32,
            gl::GLX_FBCONFIG_ID => cfg.map(|c| c.id as u32).unwrap_or(0),
            gl::GLX_EVENT_MASK => selected_events(dpy, draw) as u32,
            // Other attributes (GLX_SWAP_INTERVAL_EXT, GLX_TEXTURE_FORMAT_EXT …) belong to
            // extensions luz does not have: the value is left alone, as Mesa does.
            _ => return,
        };
        // SAFETY: an out-parameter of the program's: NULL or room for one value.
        unsafe { put(value, v) };
    })
}

// ---- Events (section 3.3.9) ----

/// The event mask glXSelectEvent gave `draw`, 0 if none.
fn selected_events(dpy: *mut Display, draw: Xid) -> c_ulong {
    let r = registry();
    r.event_masks.iter().find(|e| e.0 == dpy as usize && e.1 == draw).map(|e| e.2).unwrap_or(0)
}

/// glXSelectEvent: the events `draw` is to send (GLX_PBUFFER_CLOBBER_MASK is the one GLX 1.4
/// defines), kept as given, replacing the last mask; GLXBadDrawable for a drawable that is
/// neither a GLX drawable nor an X window. luz's pbuffers live in client memory and are never
/// clobbered, so no GLX_PBUFFER_CLOBBER event is ever sent.
#[no_mangle]
pub extern "C" fn glXSelectEvent(dpy: *mut Display, draw: Xid, event_mask: c_ulong) {
    guard((), || {
        let Some((x, info)) = setup(dpy) else { return };
        if resolve(x, dpy, draw).is_none() {
            glx_error(x, dpy, info, GLX_BAD_DRAWABLE_ERR, X_CHANGE_DRAWABLE_ATTRIBUTES, draw);
            return;
        }
        let mut r = registry();
        r.event_masks.retain(|e| !(e.0 == dpy as usize && e.1 == draw));
        if event_mask != 0 {
            r.event_masks.push((dpy as usize, draw, event_mask));
        }
    })
}

/// glXGetSelectedEvent: the mask glXSelectEvent last gave `draw` (0 if never);
/// GLXBadDrawable, and nothing written, for an unknown drawable.
#[no_mangle]
pub unsafe extern "C" fn glXGetSelectedEvent(dpy: *mut Display, draw: Xid, event_mask: *mut c_ulong) {
    guard((), || {
        let Some((x, info)) = setup(dpy) else { return };
        if resolve(x, dpy, draw).is_none() {
            glx_error(x, dpy, info, GLX_BAD_DRAWABLE_ERR, X_GET_DRAWABLE_ATTRIBUTES, draw);
            return;
        }
        // SAFETY: an out-parameter of the program's: NULL or room for one value.
        unsafe { put(event_mask, selected_events(dpy, draw)) };
    })
}

// ---- Synchronisation and swapping (sections 3.3.9–3.3.10) ----

#[no_mangle]
pub extern "C" fn glXSwapBuffers(dpy: *mut Display, drawable: Xid) {
    guard((), || {
        let Some((x, info)) = setup(dpy) else { return };
        let swapped = crate::with_ctx(|c| {
            let mine = matches!(&c.surface, Surface::Glx(s) if s.dpy == dpy && s.draw == drawable && drawable != 0);
            if mine {
                let r = c.engine.finish();
                c.engine.record(r);
                show(c, ColorBufferId::Back);
                follow_size(c);
            }
            mine
        });
        if swapped {
            return;
        }
        match resolve(x, dpy, drawable) {
            None => glx_error(x, dpy, info, GLX_BAD_DRAWABLE_ERR, X_SWAP_BUFFERS, drawable),
            Some(r) => swap_unbound(x, dpy, drawable, r.target),
        }
    })
}

#[no_mangle]
pub extern "C" fn glXWaitGL() {
    guard((), || {
        if current_glx().is_some() {
            crate::with_ctx(|c| {
                let r = c.engine.finish();
                c.engine.record(r);
                present(c);
            });
        }
    })
}

#[no_mangle]
pub extern "C" fn glXWaitX() {
    guard((), || {
        let (Some(s), Some(x)) = (current_glx(), xlib::x()) else { return };
        // SAFETY: the current context's display is open while it is current.
        unsafe { (x.sync)(s.dpy, 0) };
    })
}

/// glXUseXFont (section 3.3.11): display lists of the font's glyphs as glBitmap calls
/// ([`xfont`]).
#[no_mangle]
pub extern "C" fn glXUseXFont(font: Xid, first: c_int, count: c_int, list_base: c_int) {
    guard((), || xfont::use_x_font(font, first, count, list_base))
}

// ---- Function addresses (section 3.3.12) ----

#[no_mangle]
pub unsafe extern "C" fn glXGetProcAddress(name: *const u8) -> *const c_void {
    if name.is_null() {
        return std::ptr::null();
    }
    // SAFETY: the program passes a NUL-terminated string.
    let n = unsafe { CStr::from_ptr(name.cast()) };
    crate::proc_address(n.to_bytes()) as *const c_void
}

#[no_mangle]
pub unsafe extern "C" fn glXGetProcAddressARB(name: *const u8) -> *const c_void {
    // SAFETY: as glXGetProcAddress.
    unsafe { glXGetProcAddress(name) }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn compatibility_is_layout() {
        let c = &config::make_configs(&[VisualDesc {
            screen: 0,
            visualid: 0x21,
            depth: 24,
            class: 4,
            red_mask: 0xff0000,
            green_mask: 0xff00,
            blue_mask: 0xff,
        }])[0];
        assert!(compatible(c, 24, 4, [0xff0000, 0xff00, 0xff]));
        assert!(!compatible(c, 32, 4, [0xff0000, 0xff00, 0xff]));
        assert!(!compatible(c, 24, 5, [0xff0000, 0xff00, 0xff]));
    }

    #[test]
    fn no_display_fails_cleanly() {
        let mut a = 7;
        let mut b = 7;
        assert_eq!(glXQueryVersion(std::ptr::null_mut(), &mut a, &mut b), 0);
        assert_eq!((a, b), (7, 7));
        assert_eq!(glXQueryExtension(std::ptr::null_mut(), &mut a, &mut b), 0);
        assert!(glXQueryExtensionsString(std::ptr::null_mut(), 0).is_null());
        assert!(glXChooseVisual(std::ptr::null_mut(), 0, std::ptr::null_mut()).is_null());
        assert_eq!(glXMakeCurrent(std::ptr::null_mut(), 0, std::ptr::null_mut()), 0);
        assert!(glXGetCurrentContext().is_null());
        assert_eq!(glXGetCurrentDrawable(), 0);
    }

    #[test]
    fn client_strings() {
        // SAFETY: static NUL-terminated strings.
        let s = |p: *const c_char| unsafe { CStr::from_ptr(p) }.to_str().unwrap().to_string();
        assert_eq!(s(glXGetClientString(std::ptr::null_mut(), gl::GLX_VERSION as c_int)), "1.4");
        assert_eq!(s(glXGetClientString(std::ptr::null_mut(), gl::GLX_VENDOR as c_int)), "luz");
        assert!(glXGetClientString(std::ptr::null_mut(), 99).is_null());
    }

    #[test]
    fn proc_addresses_include_glx() {
        // SAFETY: NUL-terminated names.
        unsafe {
            assert!(!glXGetProcAddressARB(b"glXSwapBuffers\0".as_ptr()).is_null());
            assert!(!glXGetProcAddress(b"glBegin\0".as_ptr()).is_null());
            assert!(glXGetProcAddress(b"glXFooBar\0".as_ptr()).is_null());
        }
    }
}
