//! The few Xlib (and MIT-SHM) functions and structures GLX needs, loaded with dlopen on first
//! use so that libluz_gl.so never depends on libX11 at link time (OSMesa users need no X).
//!
//! In: nothing but the library names libX11.so.6 and libXext.so.6. Out: [`x`], a table of
//! function pointers, or `None` when libX11 cannot be loaded (every GLX entry point then fails
//! cleanly). Invariants: the structure layouts below are Xlib's public ones (X11/Xlib.h,
//! X11/Xutil.h, X11/extensions/XShm.h) for LP64; the table is filled once and never changes.

use std::ffi::{c_char, c_int, c_long, c_uint, c_ulong, c_void};
use std::sync::OnceLock;

pub type Display = c_void;
pub type Xid = c_ulong;
pub type Gc = *mut c_void;
pub type Bool = c_int;

pub const TRUE_COLOR: c_int = 4;
pub const Z_PIXMAP: c_int = 2;
pub const LSB_FIRST: c_int = 0;
pub const XY_PIXMAP: c_int = 1;
pub const VISUAL_SCREEN_MASK: c_long = 0x2;
pub const VISUAL_ID_MASK: c_long = 0x1;
/// Core X error codes.
pub const BAD_VALUE: u8 = 2;
pub const BAD_MATCH: u8 = 8;
pub const BAD_ACCESS: u8 = 10;
pub const BAD_ALLOC: u8 = 11;

#[repr(C)]
pub struct Visual {
    pub ext_data: *mut c_void,
    pub visualid: c_ulong,
    pub class: c_int,
    pub red_mask: c_ulong,
    pub green_mask: c_ulong,
    pub blue_mask: c_ulong,
    pub bits_per_rgb: c_int,
    pub map_entries: c_int,
}

#[repr(C)]
#[derive(Clone, Copy)]
pub struct XVisualInfo {
    pub visual: *mut Visual,
    pub visualid: c_ulong,
    pub screen: c_int,
    pub depth: c_int,
    pub class: c_int,
    pub red_mask: c_ulong,
    pub green_mask: c_ulong,
    pub blue_mask: c_ulong,
    pub colormap_size: c_int,
    pub bits_per_rgb: c_int,
}

#[repr(C)]
pub struct XWindowAttributes {
    pub x: c_int,
    pub y: c_int,
    pub width: c_int,
    pub height: c_int,
    pub border_width: c_int,
    pub depth: c_int,
    pub visual: *mut Visual,
    pub root: Xid,
    pub class: c_int,
    pub bit_gravity: c_int,
    pub win_gravity: c_int,
    pub backing_store: c_int,
    pub backing_planes: c_ulong,
    pub backing_pixel: c_ulong,
    pub save_under: Bool,
    pub colormap: Xid,
    pub map_installed: Bool,
    pub map_state: c_int,
    pub all_event_masks: c_long,
    pub your_event_mask: c_long,
    pub do_not_propagate_mask: c_long,
    pub override_redirect: Bool,
    pub screen: *mut c_void,
}

#[repr(C)]
pub struct XImage {
    pub width: c_int,
    pub height: c_int,
    pub xoffset: c_int,
    pub format: c_int,
    pub data: *mut c_char,
    pub byte_order: c_int,
    pub bitmap_unit: c_int,
    pub bitmap_bit_order: c_int,
    pub bitmap_pad: c_int,
    pub depth: c_int,
    pub bytes_per_line: c_int,
    pub bits_per_pixel: c_int,
    pub red_mask: c_ulong,
    pub green_mask: c_ulong,
    pub blue_mask: c_ulong,
    pub obdata: *mut c_char,
    pub funcs: [*mut c_void; 6],
}

#[repr(C)]
pub struct XErrorEvent {
    pub type_: c_int,
    pub display: *mut Display,
    pub resourceid: Xid,
    pub serial: c_ulong,
    pub error_code: u8,
    pub request_code: u8,
    pub minor_code: u8,
}

#[repr(C)]
pub struct XShmSegmentInfo {
    pub shmseg: c_ulong,
    pub shmid: c_int,
    pub shmaddr: *mut c_char,
    pub read_only: Bool,
}

/// One glyph's metrics (X11/Xlib.h `XCharStruct`).
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct XCharStruct {
    pub lbearing: i16,
    pub rbearing: i16,
    pub width: i16,
    pub ascent: i16,
    pub descent: i16,
    pub attributes: u16,
}

/// A font's metrics as XQueryFont returns them (X11/Xlib.h `XFontStruct`).
#[repr(C)]
pub struct XFontStruct {
    pub ext_data: *mut c_void,
    pub fid: Xid,
    pub direction: c_uint,
    pub min_char_or_byte2: c_uint,
    pub max_char_or_byte2: c_uint,
    pub min_byte1: c_uint,
    pub max_byte1: c_uint,
    pub all_chars_exist: Bool,
    pub default_char: c_uint,
    pub n_properties: c_int,
    pub properties: *mut c_void,
    pub min_bounds: XCharStruct,
    pub max_bounds: XCharStruct,
    pub per_char: *mut XCharStruct,
    pub ascent: c_int,
    pub descent: c_int,
}

/// A 16-bit character for XDrawString16: `byte1` is the high byte.
#[repr(C)]
pub struct XChar2b {
    pub byte1: u8,
    pub byte2: u8,
}

pub type ErrorHandler = Option<unsafe extern "C" fn(*mut Display, *mut XErrorEvent) -> c_int>;

/// Xlib's entry points, resolved by name.
pub struct Xlib {
    pub default_screen: unsafe extern "C" fn(*mut Display) -> c_int,
    pub screen_count: unsafe extern "C" fn(*mut Display) -> c_int,
    pub root_window: unsafe extern "C" fn(*mut Display, c_int) -> Xid,
    pub get_visual_info: unsafe extern "C" fn(*mut Display, c_long, *mut XVisualInfo, *mut c_int) -> *mut XVisualInfo,
    pub visual_id_from_visual: unsafe extern "C" fn(*mut Visual) -> c_ulong,
    pub get_window_attributes: unsafe extern "C" fn(*mut Display, Xid, *mut XWindowAttributes) -> c_int,
    pub get_geometry: unsafe extern "C" fn(
        *mut Display,
        Xid,
        *mut Xid,
        *mut c_int,
        *mut c_int,
        *mut c_uint,
        *mut c_uint,
        *mut c_uint,
        *mut c_uint,
    ) -> c_int,
    pub create_gc: unsafe extern "C" fn(*mut Display, Xid, c_ulong, *mut c_void) -> Gc,
    pub free_gc: unsafe extern "C" fn(*mut Display, Gc) -> c_int,
    pub init_image: unsafe extern "C" fn(*mut XImage) -> c_int,
    pub put_image:
        unsafe extern "C" fn(*mut Display, Xid, Gc, *mut XImage, c_int, c_int, c_int, c_int, c_uint, c_uint) -> c_int,
    pub create_pixmap: unsafe extern "C" fn(*mut Display, Xid, c_uint, c_uint, c_uint) -> Xid,
    pub free_pixmap: unsafe extern "C" fn(*mut Display, Xid) -> c_int,
    pub free: unsafe extern "C" fn(*mut c_void) -> c_int,
    pub sync: unsafe extern "C" fn(*mut Display, Bool) -> c_int,
    pub flush: unsafe extern "C" fn(*mut Display) -> c_int,
    pub set_error_handler: unsafe extern "C" fn(ErrorHandler) -> ErrorHandler,
    pub query_extension: unsafe extern "C" fn(*mut Display, *const c_char, *mut c_int, *mut c_int, *mut c_int) -> Bool,
    pub next_request: unsafe extern "C" fn(*mut Display) -> c_ulong,
    pub display_string: unsafe extern "C" fn(*mut Display) -> *mut c_char,
    pub shm: Option<Shm>,
    // For glXUseXFont (xfont.rs).
    pub query_font: unsafe extern "C" fn(*mut Display, Xid) -> *mut XFontStruct,
    pub free_font_info: unsafe extern "C" fn(*mut *mut c_char, *mut XFontStruct, c_int) -> c_int,
    pub set_font: unsafe extern "C" fn(*mut Display, Gc, Xid) -> c_int,
    pub set_foreground: unsafe extern "C" fn(*mut Display, Gc, c_ulong) -> c_int,
    pub fill_rectangle: unsafe extern "C" fn(*mut Display, Xid, Gc, c_int, c_int, c_uint, c_uint) -> c_int,
    pub draw_string16: unsafe extern "C" fn(*mut Display, Xid, Gc, c_int, c_int, *const XChar2b, c_int) -> c_int,
    pub get_image: unsafe extern "C" fn(*mut Display, Xid, c_int, c_int, c_uint, c_uint, c_ulong, c_int) -> *mut XImage,
}

/// MIT-SHM from libXext.
pub struct Shm {
    pub query_extension: unsafe extern "C" fn(*mut Display) -> Bool,
    pub attach: unsafe extern "C" fn(*mut Display, *mut XShmSegmentInfo) -> Bool,
    pub detach: unsafe extern "C" fn(*mut Display, *mut XShmSegmentInfo) -> Bool,
    pub put_image: unsafe extern "C" fn(
        *mut Display,
        Xid,
        Gc,
        *mut XImage,
        c_int,
        c_int,
        c_int,
        c_int,
        c_uint,
        c_uint,
        Bool,
    ) -> Bool,
}

extern "C" {
    fn dlopen(filename: *const c_char, flag: c_int) -> *mut c_void;
    fn dlsym(handle: *mut c_void, symbol: *const c_char) -> *mut c_void;
    pub fn shmget(key: c_int, size: usize, flags: c_int) -> c_int;
    pub fn shmat(id: c_int, addr: *const c_void, flags: c_int) -> *mut c_void;
    pub fn shmdt(addr: *const c_void) -> c_int;
    pub fn shmctl(id: c_int, cmd: c_int, buf: *mut c_void) -> c_int;
    pub fn malloc(size: usize) -> *mut c_void;
}

pub const IPC_PRIVATE: c_int = 0;
pub const IPC_CREAT: c_int = 0o1000;
pub const IPC_RMID: c_int = 0;

const RTLD_NOW: c_int = 2;
const RTLD_GLOBAL: c_int = 0x100;

/// Looks `name` (NUL-terminated) up in `lib` and casts it to the function type `T`.
///
/// # Safety
/// `T` must be the C type of the named function.
unsafe fn sym<T: Copy>(lib: *mut c_void, name: &[u8]) -> Option<T> {
    // SAFETY: `lib` is a handle dlopen returned and `name` ends in NUL.
    let p = unsafe { dlsym(lib, name.as_ptr().cast()) };
    if p.is_null() {
        return None;
    }
    debug_assert_eq!(std::mem::size_of::<T>(), std::mem::size_of::<*mut c_void>());
    // SAFETY: the caller names the function's C type; function pointers are pointer-sized.
    Some(unsafe { std::mem::transmute_copy::<*mut c_void, T>(&p) })
}

fn load() -> Option<Xlib> {
    // SAFETY: dlopen with a NUL-terminated name; libX11 is already in a process that opened a
    // display, so this only takes another reference to it.
    let lib = unsafe { dlopen(c"libX11.so.6".as_ptr(), RTLD_NOW | RTLD_GLOBAL) };
    if lib.is_null() {
        return None;
    }
    // SAFETY: each name is paired with its C signature from Xlib.h.
    unsafe {
        let shm = {
            let ext = dlopen(c"libXext.so.6".as_ptr(), RTLD_NOW | RTLD_GLOBAL);
            if ext.is_null() {
                None
            } else {
                (|| {
                    Some(Shm {
                        query_extension: sym(ext, b"XShmQueryExtension\0")?,
                        attach: sym(ext, b"XShmAttach\0")?,
                        detach: sym(ext, b"XShmDetach\0")?,
                        put_image: sym(ext, b"XShmPutImage\0")?,
                    })
                })()
            }
        };
        Some(Xlib {
            default_screen: sym(lib, b"XDefaultScreen\0")?,
            screen_count: sym(lib, b"XScreenCount\0")?,
            root_window: sym(lib, b"XRootWindow\0")?,
            get_visual_info: sym(lib, b"XGetVisualInfo\0")?,
            visual_id_from_visual: sym(lib, b"XVisualIDFromVisual\0")?,
            get_window_attributes: sym(lib, b"XGetWindowAttributes\0")?,
            get_geometry: sym(lib, b"XGetGeometry\0")?,
            create_gc: sym(lib, b"XCreateGC\0")?,
            free_gc: sym(lib, b"XFreeGC\0")?,
            init_image: sym(lib, b"XInitImage\0")?,
            put_image: sym(lib, b"XPutImage\0")?,
            create_pixmap: sym(lib, b"XCreatePixmap\0")?,
            free_pixmap: sym(lib, b"XFreePixmap\0")?,
            free: sym(lib, b"XFree\0")?,
            sync: sym(lib, b"XSync\0")?,
            flush: sym(lib, b"XFlush\0")?,
            set_error_handler: sym(lib, b"XSetErrorHandler\0")?,
            query_extension: sym(lib, b"XQueryExtension\0")?,
            next_request: sym(lib, b"XNextRequest\0")?,
            display_string: sym(lib, b"XDisplayString\0")?,
            shm,
            query_font: sym(lib, b"XQueryFont\0")?,
            free_font_info: sym(lib, b"XFreeFontInfo\0")?,
            set_font: sym(lib, b"XSetFont\0")?,
            set_foreground: sym(lib, b"XSetForeground\0")?,
            fill_rectangle: sym(lib, b"XFillRectangle\0")?,
            draw_string16: sym(lib, b"XDrawString16\0")?,
            get_image: sym(lib, b"XGetImage\0")?,
        })
    }
}

/// Xlib, loaded on first use; `None` when libX11.so.6 is not there.
pub fn x() -> Option<&'static Xlib> {
    static X: OnceLock<Option<Xlib>> = OnceLock::new();
    X.get_or_init(load).as_ref()
}

/// Set while [`trap`] runs: the error code of the last X error, 0 for none.
static TRAPPED: std::sync::atomic::AtomicU8 = std::sync::atomic::AtomicU8::new(0);
/// Serialises [`trap`] and [`raise`]'s look at the handler: the error handler is process-wide.
static TRAP_LOCK: std::sync::Mutex<()> = std::sync::Mutex::new(());

unsafe extern "C" fn trap_handler(_dpy: *mut Display, ev: *mut XErrorEvent) -> c_int {
    // SAFETY: Xlib passes a valid event.
    let code = unsafe { ev.as_ref() }.map(|e| e.error_code).unwrap_or(1);
    TRAPPED.store(code.max(1), std::sync::atomic::Ordering::Relaxed);
    0
}

/// Runs `f` (X requests on `dpy`) with X errors caught instead of going to the program's
/// handler; returns `f`'s value and the error code of an X error it raised (0: none).
pub fn trap<R>(x: &Xlib, dpy: *mut Display, f: impl FnOnce() -> R) -> (R, u8) {
    let _held = TRAP_LOCK.lock().unwrap_or_else(|e| e.into_inner());
    // SAFETY: `dpy` is the program's open display; the handler is restored before returning.
    unsafe {
        (x.sync)(dpy, 0);
        TRAPPED.store(0, std::sync::atomic::Ordering::Relaxed);
        let old = (x.set_error_handler)(Some(trap_handler));
        let r = f();
        (x.sync)(dpy, 0);
        (x.set_error_handler)(old);
        (r, TRAPPED.load(std::sync::atomic::Ordering::Relaxed))
    }
}

/// Reports an error the way Xlib reports one from the server: the program's error handler is
/// called with a synthesized event (Mesa's xlib GLX calls `_XError` to the same effect).
pub fn raise(x: &Xlib, dpy: *mut Display, error_code: u8, request_code: u8, minor_code: u8, resource: Xid) {
    // The handler is read under the trap's lock: without it another thread's raise could read
    // Xlib's default (which exits) in between, or a trap's temporary handler. It is called with
    // the lock released, so a handler that calls GLX again does not wait on itself.
    let handler = {
        let _held = TRAP_LOCK.lock().unwrap_or_else(|e| e.into_inner());
        // SAFETY: setting the handler to NULL installs Xlib's default and returns the
        // program's, which is put back at once.
        unsafe {
            let handler = (x.set_error_handler)(None);
            (x.set_error_handler)(handler);
            handler
        }
    };
    // SAFETY: the event lives across the call of the program's handler.
    unsafe {
        let mut ev = XErrorEvent {
            type_: 0,
            display: dpy,
            resourceid: resource,
            serial: (x.next_request)(dpy).wrapping_sub(1),
            error_code,
            request_code,
            minor_code,
        };
        if let Some(h) = handler {
            h(dpy, &mut ev);
        }
    }
}
