/* fuzz.c: random GL 1.x call sequences over the C ABI (issue 12).
 *
 *   fuzz [--seed S] [--calls N] [--lists] [--keep FILE] [--emit-c]
 *
 * In: a seed and a number of calls. Call i is generated from rt_key(seed, i) alone: an entry of
 * the call table (weighted; --lists makes display-list calls frequent) and its arguments, drawn
 * per parameter kind: the enums valid for the parameter, garbage enums, 0, -1, INT_MAX, INT_MIN,
 * NaN, +-Inf, 1e30, -FLT_MAX, small ranges (rt_real, rt_int). Pointers go through rt.h, which sizes
 * every buffer from the state the call will use.
 * Out: the calls made on the current library (exit 0 and "fuzz: done" on stderr when the process
 * survives), or with --emit-c a C program on stdout making exactly the same calls: one line per
 * call over rt.h, which it includes (checking RT_GENERATION, so that a program reduced under other
 * value draws does not build) or with --standalone embeds whole. --keep FILE makes only the call
 * indices listed in FILE (whitespace separated), which is how the reducer replays subsets.
 * Built with -DRT_GLX the context is a GLX window under $DISPLAY and the table has GLX calls too.
 */
#include "rt.h"
#ifdef RT_GLX
#include "rt_glx.h"
#endif
#include <stdarg.h>
#include <time.h>

/* ---- arguments: drawn from the call's stream, and written down for --emit-c ---- */

typedef struct {
    uint64_t *s;
    char text[2048];
    size_t len;
    int n;
} Args;

static int g_emit;

static void put(Args *a, const char *fmt, ...)
{
    va_list ap;
    if (!g_emit)
        return;
    if (a->n++ && a->len + 2 < sizeof a->text) {
        memcpy(a->text + a->len, ", ", 2);
        a->len += 2;
    }
    va_start(ap, fmt);
    if (a->len < sizeof a->text)
        a->len += (size_t)vsnprintf(a->text + a->len, sizeof a->text - a->len, fmt, ap);
    va_end(ap);
    if (a->len > sizeof a->text - 1)
        a->len = sizeof a->text - 1;
}

static void put_real(Args *a, double v, const char *cast)
{
    if (isnan(v))
        put(a, "%sNAN", cast);
    else if (isinf(v))
        put(a, "%s%sINFINITY", cast, v < 0 ? "-" : "");
    else
        put(a, "%s%a", cast, v);
}

static GLint gi(Args *a) { GLint v = rt_int(a->s); put(a, "%d", v); return v; }
static GLuint gu(Args *a) { GLuint v = (GLuint)rt_int(a->s); put(a, "%uu", v); return v; }
static GLshort gs(Args *a) { GLshort v = (GLshort)rt_int(a->s); put(a, "%d", v); return v; }
static GLushort gus(Args *a) { GLushort v = (GLushort)rt_int(a->s); put(a, "%u", v); return v; }
static GLbyte gb(Args *a) { GLbyte v = (GLbyte)rt_int(a->s); put(a, "%d", v); return v; }
static GLubyte gub(Args *a) { GLubyte v = (GLubyte)rt_int(a->s); put(a, "%u", v); return v; }
static GLfloat gf(Args *a) { GLfloat v = (GLfloat)rt_real(a->s); put_real(a, v, "(GLfloat)"); return v; }
static GLdouble gd(Args *a) { GLdouble v = rt_real(a->s); put_real(a, v, ""); return v; }
static GLboolean gbool(Args *a)
{
    GLboolean v = (GLboolean)((rt_next(a->s) & 7) ? (int32_t)rt_below(a->s, 2) : rt_int(a->s));
    put(a, "%u", v);
    return v;
}

/* A size: small mostly, then medium, then any integer. */
static GLsizei gz(Args *a)
{
    unsigned k = rt_below(a->s, 100);
    GLsizei v = k < 70 ? (GLsizei)rt_below(a->s, 65) : k < 88 ? (GLsizei)rt_below(a->s, 513) : rt_int(a->s);
    put(a, "%d", v);
    return v;
}

/* A name (list, texture, buffer, query): small mostly, so that it meets the objects made before. */
static GLuint gname(Args *a)
{
    GLuint v = (rt_next(a->s) & 15) ? (GLuint)rt_below(a->s, 40) : (GLuint)rt_int(a->s);
    put(a, "%uu", v);
    return v;
}

static uint64_t gkey(Args *a)
{
    uint64_t v = rt_next(a->s);
    put(a, "0x%016llXULL", (unsigned long long)v);
    return v;
}

/* An enum: one of the valid values mostly, else garbage. */
static GLenum ge_of(Args *a, const GLenum *valid, unsigned n)
{
    unsigned k = rt_below(a->s, 100);
    GLenum v;
    if (k < 88 && n)
        v = valid[rt_below(a->s, n)];
    else if (k < 92)
        v = n ? valid[rt_below(a->s, n)] + 1 : 0;
    else if (k < 95)
        v = 0;
    else if (k < 97)
        v = 0xFFFFFFFFu;
    else
        v = (GLenum)rt_below(a->s, 0x10000);
    put(a, "0x%04X", v);
    return v;
}
#define GE(a, list) ge_of(a, list, sizeof list / sizeof list[0])

static void put_text(Args *a, const char *t) { put(a, "%s", t); }

#define VEC(name, T, fn)                                                       \
    static const T *name(Args *a, unsigned n)                                \
    {                                                                         \
        uint64_t k = rt_next(a->s);                                           \
        put(a, #fn "(0x%016llXULL, %u)", (unsigned long long)k, n);           \
        return fn(k, n);                                                      \
    }
VEC(gfv, GLfloat, rt_fv)
VEC(gdv, GLdouble, rt_dv)
VEC(giv, GLint, rt_iv)
VEC(guiv, GLuint, rt_uiv)
VEC(gsv, GLshort, rt_sv)
VEC(gusv, GLushort, rt_usv)
VEC(gbv, GLbyte, rt_bv)
VEC(gubv, GLubyte, rt_ubv)

/* ---- enum lists ---- */

static const GLenum e_prims[] = {GL_POINTS, GL_LINES, GL_LINE_LOOP, GL_LINE_STRIP, GL_TRIANGLES,
    GL_TRIANGLE_STRIP, GL_TRIANGLE_FAN, GL_QUADS, GL_QUAD_STRIP, GL_POLYGON};
static const GLenum e_caps[] = {GL_ALPHA_TEST, GL_AUTO_NORMAL, GL_BLEND, GL_CLIP_PLANE0,
    GL_CLIP_PLANE5, GL_COLOR_LOGIC_OP, GL_COLOR_MATERIAL, GL_COLOR_SUM, GL_CULL_FACE, GL_DEPTH_TEST,
    GL_DITHER, GL_FOG, GL_LIGHT0, GL_LIGHT1, GL_LIGHT7, GL_LIGHTING, GL_LINE_SMOOTH,
    GL_LINE_STIPPLE, GL_INDEX_LOGIC_OP, GL_MAP1_COLOR_4, GL_MAP1_INDEX, GL_MAP1_NORMAL,
    GL_MAP1_TEXTURE_COORD_2, GL_MAP1_VERTEX_3, GL_MAP1_VERTEX_4, GL_MAP2_COLOR_4,
    GL_MAP2_TEXTURE_COORD_2, GL_MAP2_VERTEX_3, GL_MAP2_VERTEX_4, GL_MAP2_NORMAL, GL_MULTISAMPLE,
    GL_NORMALIZE, GL_POINT_SMOOTH, GL_POLYGON_OFFSET_FILL, GL_POLYGON_OFFSET_LINE,
    GL_POLYGON_OFFSET_POINT, GL_POLYGON_SMOOTH, GL_POLYGON_STIPPLE, GL_RESCALE_NORMAL,
    GL_SAMPLE_ALPHA_TO_COVERAGE, GL_SCISSOR_TEST, GL_STENCIL_TEST, GL_TEXTURE_1D, GL_TEXTURE_2D,
    GL_TEXTURE_3D, GL_TEXTURE_CUBE_MAP, GL_TEXTURE_GEN_Q, GL_TEXTURE_GEN_R, GL_TEXTURE_GEN_S,
    GL_TEXTURE_GEN_T, GL_SCISSOR_TEST, GL_DEPTH_TEST, GL_LIGHTING, GL_TEXTURE_2D};
static const GLenum e_client[] = {GL_VERTEX_ARRAY, GL_NORMAL_ARRAY, GL_COLOR_ARRAY,
    GL_SECONDARY_COLOR_ARRAY, GL_INDEX_ARRAY, GL_FOG_COORD_ARRAY, GL_EDGE_FLAG_ARRAY,
    GL_TEXTURE_COORD_ARRAY, GL_VERTEX_ARRAY, GL_COLOR_ARRAY};
static const GLenum e_formats[] = {GL_COLOR_INDEX, GL_STENCIL_INDEX, GL_DEPTH_COMPONENT, GL_RED,
    GL_GREEN, GL_BLUE, GL_ALPHA, GL_RGB, GL_RGBA, GL_BGR, GL_BGRA, GL_LUMINANCE,
    GL_LUMINANCE_ALPHA, GL_RGBA, GL_RGB};
static const GLenum e_types[] = {GL_UNSIGNED_BYTE, GL_BYTE, GL_BITMAP, GL_UNSIGNED_SHORT, GL_SHORT,
    GL_UNSIGNED_INT, GL_INT, GL_FLOAT, GL_UNSIGNED_BYTE_3_3_2, GL_UNSIGNED_BYTE_2_3_3_REV,
    GL_UNSIGNED_SHORT_5_6_5, GL_UNSIGNED_SHORT_5_6_5_REV, GL_UNSIGNED_SHORT_4_4_4_4,
    GL_UNSIGNED_SHORT_4_4_4_4_REV, GL_UNSIGNED_SHORT_5_5_5_1, GL_UNSIGNED_SHORT_1_5_5_5_REV,
    GL_UNSIGNED_INT_8_8_8_8, GL_UNSIGNED_INT_8_8_8_8_REV, GL_UNSIGNED_INT_10_10_10_2,
    GL_UNSIGNED_INT_2_10_10_10_REV, GL_UNSIGNED_BYTE, GL_UNSIGNED_BYTE, GL_FLOAT};
static const GLenum e_ifmts[] = {1, 2, 3, 4, GL_ALPHA, GL_ALPHA8, GL_LUMINANCE, GL_LUMINANCE8,
    GL_LUMINANCE_ALPHA, GL_INTENSITY, GL_INTENSITY8, GL_RGB, GL_R3_G3_B2, GL_RGB5, GL_RGB8,
    GL_RGB10, GL_RGB16, GL_RGBA, GL_RGBA2, GL_RGBA4, GL_RGB5_A1, GL_RGBA8, GL_RGB10_A2, GL_RGBA16,
    GL_DEPTH_COMPONENT, GL_DEPTH_COMPONENT16, GL_DEPTH_COMPONENT24, GL_COMPRESSED_RGB,
    GL_COMPRESSED_RGBA, GL_COMPRESSED_ALPHA, GL_COMPRESSED_LUMINANCE, GL_RGBA, GL_RGB};
static const GLenum e_tex1[] = {GL_TEXTURE_1D, GL_PROXY_TEXTURE_1D};
static const GLenum e_tex2[] = {GL_TEXTURE_2D, GL_PROXY_TEXTURE_2D, GL_TEXTURE_CUBE_MAP_POSITIVE_X,
    GL_TEXTURE_CUBE_MAP_NEGATIVE_X, GL_TEXTURE_CUBE_MAP_POSITIVE_Y, GL_TEXTURE_CUBE_MAP_NEGATIVE_Y,
    GL_TEXTURE_CUBE_MAP_POSITIVE_Z, GL_TEXTURE_CUBE_MAP_NEGATIVE_Z, GL_PROXY_TEXTURE_CUBE_MAP,
    GL_TEXTURE_2D, GL_TEXTURE_2D};
static const GLenum e_tex3[] = {GL_TEXTURE_3D, GL_PROXY_TEXTURE_3D};
static const GLenum e_texbind[] = {GL_TEXTURE_1D, GL_TEXTURE_2D, GL_TEXTURE_3D, GL_TEXTURE_CUBE_MAP};
static const GLenum e_texget[] = {GL_TEXTURE_1D, GL_TEXTURE_2D, GL_TEXTURE_3D,
    GL_TEXTURE_CUBE_MAP_POSITIVE_X, GL_TEXTURE_CUBE_MAP_NEGATIVE_Z, GL_PROXY_TEXTURE_2D};
static const GLenum e_texparam[] = {GL_TEXTURE_MIN_FILTER, GL_TEXTURE_MAG_FILTER, GL_TEXTURE_WRAP_S,
    GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R, GL_TEXTURE_BORDER_COLOR, GL_TEXTURE_PRIORITY,
    GL_TEXTURE_MIN_LOD, GL_TEXTURE_MAX_LOD, GL_TEXTURE_BASE_LEVEL, GL_TEXTURE_MAX_LEVEL,
    GL_TEXTURE_LOD_BIAS, GL_DEPTH_TEXTURE_MODE, GL_TEXTURE_COMPARE_MODE, GL_TEXTURE_COMPARE_FUNC,
    GL_GENERATE_MIPMAP};
static const GLenum e_texvals[] = {GL_NEAREST, GL_LINEAR, GL_NEAREST_MIPMAP_NEAREST,
    GL_LINEAR_MIPMAP_NEAREST, GL_NEAREST_MIPMAP_LINEAR, GL_LINEAR_MIPMAP_LINEAR, GL_CLAMP,
    GL_CLAMP_TO_EDGE, GL_CLAMP_TO_BORDER, GL_REPEAT, GL_MIRRORED_REPEAT, GL_LUMINANCE,
    GL_INTENSITY, GL_ALPHA, GL_COMPARE_R_TO_TEXTURE, GL_NONE, GL_LEQUAL, GL_GEQUAL, GL_NEVER, 0, 1,
    1000, GL_TRUE};
static const GLenum e_levelparam[] = {GL_TEXTURE_WIDTH, GL_TEXTURE_HEIGHT, GL_TEXTURE_DEPTH,
    GL_TEXTURE_BORDER, GL_TEXTURE_INTERNAL_FORMAT, GL_TEXTURE_RED_SIZE, GL_TEXTURE_ALPHA_SIZE,
    GL_TEXTURE_LUMINANCE_SIZE, GL_TEXTURE_DEPTH_SIZE, GL_TEXTURE_COMPRESSED,
    GL_TEXTURE_COMPRESSED_IMAGE_SIZE, GL_TEXTURE_INTENSITY_SIZE};
static const GLenum e_envtarget[] = {GL_TEXTURE_ENV, GL_TEXTURE_FILTER_CONTROL, GL_POINT_SPRITE};
static const GLenum e_envparam[] = {GL_TEXTURE_ENV_MODE, GL_TEXTURE_ENV_COLOR, GL_COMBINE_RGB,
    GL_COMBINE_ALPHA, GL_SOURCE0_RGB, GL_SOURCE1_RGB, GL_SOURCE2_RGB, GL_SOURCE0_ALPHA,
    GL_OPERAND0_RGB, GL_OPERAND1_ALPHA, GL_RGB_SCALE, GL_ALPHA_SCALE, GL_TEXTURE_LOD_BIAS,
    GL_COORD_REPLACE};
static const GLenum e_envvals[] = {GL_MODULATE, GL_DECAL, GL_BLEND, GL_REPLACE, GL_ADD, GL_COMBINE,
    GL_ADD_SIGNED, GL_INTERPOLATE, GL_SUBTRACT, GL_DOT3_RGB, GL_DOT3_RGBA, GL_TEXTURE,
    GL_CONSTANT, GL_PRIMARY_COLOR, GL_PREVIOUS, GL_SRC_COLOR, GL_ONE_MINUS_SRC_ALPHA, 1, 2, 4};
static const GLenum e_coords[] = {GL_S, GL_T, GL_R, GL_Q};
static const GLenum e_genparam[] = {GL_TEXTURE_GEN_MODE, GL_OBJECT_PLANE, GL_EYE_PLANE};
static const GLenum e_genvals[] = {GL_OBJECT_LINEAR, GL_EYE_LINEAR, GL_SPHERE_MAP, GL_NORMAL_MAP,
    GL_REFLECTION_MAP};
static const GLenum e_lights[] = {GL_LIGHT0, GL_LIGHT1, GL_LIGHT2, GL_LIGHT7, GL_LIGHT0 + 8};
static const GLenum e_lightparam[] = {GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_POSITION,
    GL_SPOT_DIRECTION, GL_SPOT_EXPONENT, GL_SPOT_CUTOFF, GL_CONSTANT_ATTENUATION,
    GL_LINEAR_ATTENUATION, GL_QUADRATIC_ATTENUATION};
static const GLenum e_modelparam[] = {GL_LIGHT_MODEL_AMBIENT, GL_LIGHT_MODEL_LOCAL_VIEWER,
    GL_LIGHT_MODEL_TWO_SIDE, GL_LIGHT_MODEL_COLOR_CONTROL};
static const GLenum e_faces[] = {GL_FRONT, GL_BACK, GL_FRONT_AND_BACK};
static const GLenum e_matparam[] = {GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_EMISSION, GL_SHININESS,
    GL_AMBIENT_AND_DIFFUSE, GL_COLOR_INDEXES};
static const GLenum e_fogparam[] = {GL_FOG_MODE, GL_FOG_DENSITY, GL_FOG_START, GL_FOG_END,
    GL_FOG_INDEX, GL_FOG_COLOR, GL_FOG_COORD_SRC};
static const GLenum e_funcs[] = {GL_NEVER, GL_LESS, GL_EQUAL, GL_LEQUAL, GL_GREATER, GL_NOTEQUAL,
    GL_GEQUAL, GL_ALWAYS};
static const GLenum e_blend[] = {GL_ZERO, GL_ONE, GL_SRC_COLOR, GL_ONE_MINUS_SRC_COLOR,
    GL_DST_COLOR, GL_ONE_MINUS_DST_COLOR, GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_DST_ALPHA,
    GL_ONE_MINUS_DST_ALPHA, GL_SRC_ALPHA_SATURATE, GL_CONSTANT_COLOR, GL_CONSTANT_ALPHA};
static const GLenum e_blendeq[] = {GL_FUNC_ADD, GL_FUNC_SUBTRACT, GL_FUNC_REVERSE_SUBTRACT, GL_MIN,
    GL_MAX};
static const GLenum e_stencilop[] = {GL_KEEP, GL_ZERO, GL_REPLACE, GL_INCR, GL_DECR, GL_INVERT,
    GL_INCR_WRAP, GL_DECR_WRAP};
static const GLenum e_logic[] = {GL_CLEAR, GL_AND, GL_COPY, GL_XOR, GL_OR, GL_NOR, GL_EQUIV,
    GL_INVERT, GL_NAND, GL_SET, GL_COPY_INVERTED, GL_AND_REVERSE};
static const GLenum e_buffers[] = {GL_NONE, GL_FRONT, GL_BACK, GL_LEFT, GL_RIGHT, GL_FRONT_LEFT,
    GL_BACK_LEFT, GL_FRONT_AND_BACK, GL_AUX0, GL_FRONT, GL_BACK};
static const GLenum e_polymode[] = {GL_POINT, GL_LINE, GL_FILL};
static const GLenum e_hints[] = {GL_PERSPECTIVE_CORRECTION_HINT, GL_POINT_SMOOTH_HINT,
    GL_LINE_SMOOTH_HINT, GL_POLYGON_SMOOTH_HINT, GL_FOG_HINT, GL_GENERATE_MIPMAP_HINT,
    GL_TEXTURE_COMPRESSION_HINT};
static const GLenum e_hintmodes[] = {GL_FASTEST, GL_NICEST, GL_DONT_CARE};
static const GLenum e_matrix[] = {GL_MODELVIEW, GL_PROJECTION, GL_TEXTURE, GL_COLOR};
static const GLenum e_store[] = {GL_UNPACK_SWAP_BYTES, GL_UNPACK_LSB_FIRST, GL_UNPACK_ROW_LENGTH,
    GL_UNPACK_SKIP_ROWS, GL_UNPACK_SKIP_PIXELS, GL_UNPACK_ALIGNMENT, GL_UNPACK_IMAGE_HEIGHT,
    GL_UNPACK_SKIP_IMAGES, GL_PACK_SWAP_BYTES, GL_PACK_LSB_FIRST, GL_PACK_ROW_LENGTH,
    GL_PACK_SKIP_ROWS, GL_PACK_SKIP_PIXELS, GL_PACK_ALIGNMENT, GL_PACK_IMAGE_HEIGHT,
    GL_PACK_SKIP_IMAGES};
static const GLenum e_storevals[] = {0, 1, 2, 4, 8, 3, 16, 100};
static const GLenum e_transfer[] = {GL_MAP_COLOR, GL_MAP_STENCIL, GL_INDEX_SHIFT, GL_INDEX_OFFSET,
    GL_RED_SCALE, GL_RED_BIAS, GL_GREEN_SCALE, GL_BLUE_BIAS, GL_ALPHA_SCALE, GL_ALPHA_BIAS,
    GL_DEPTH_SCALE, GL_DEPTH_BIAS};
static const GLenum e_maps[] = {GL_PIXEL_MAP_I_TO_I, GL_PIXEL_MAP_S_TO_S, GL_PIXEL_MAP_I_TO_R,
    GL_PIXEL_MAP_I_TO_G, GL_PIXEL_MAP_I_TO_B, GL_PIXEL_MAP_I_TO_A, GL_PIXEL_MAP_R_TO_R,
    GL_PIXEL_MAP_G_TO_G, GL_PIXEL_MAP_B_TO_B, GL_PIXEL_MAP_A_TO_A};
static const GLenum e_copytype[] = {GL_COLOR, GL_DEPTH, GL_STENCIL};
static const GLenum e_map1[] = {GL_MAP1_VERTEX_3, GL_MAP1_VERTEX_4, GL_MAP1_INDEX, GL_MAP1_COLOR_4,
    GL_MAP1_NORMAL, GL_MAP1_TEXTURE_COORD_1, GL_MAP1_TEXTURE_COORD_2, GL_MAP1_TEXTURE_COORD_3,
    GL_MAP1_TEXTURE_COORD_4};
static const GLenum e_map2[] = {GL_MAP2_VERTEX_3, GL_MAP2_VERTEX_4, GL_MAP2_INDEX, GL_MAP2_COLOR_4,
    GL_MAP2_NORMAL, GL_MAP2_TEXTURE_COORD_1, GL_MAP2_TEXTURE_COORD_2, GL_MAP2_TEXTURE_COORD_3,
    GL_MAP2_TEXTURE_COORD_4};
static const GLenum e_mapquery[] = {GL_COEFF, GL_ORDER, GL_DOMAIN};
static const GLenum e_meshmode[] = {GL_POINT, GL_LINE, GL_FILL};
static const GLenum e_rendermode[] = {GL_RENDER, GL_SELECT, GL_FEEDBACK};
static const GLenum e_fbtype[] = {GL_2D, GL_3D, GL_3D_COLOR, GL_3D_COLOR_TEXTURE, GL_4D_COLOR_TEXTURE};
static const GLenum e_listmode[] = {GL_COMPILE, GL_COMPILE_AND_EXECUTE};
static const GLenum e_listtype[] = {GL_BYTE, GL_UNSIGNED_BYTE, GL_SHORT, GL_UNSIGNED_SHORT, GL_INT,
    GL_UNSIGNED_INT, GL_FLOAT, GL_2_BYTES, GL_3_BYTES, GL_4_BYTES};
static const GLenum e_vtypes[] = {GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE};
static const GLenum e_ctypes[] = {GL_BYTE, GL_UNSIGNED_BYTE, GL_SHORT, GL_UNSIGNED_SHORT, GL_INT,
    GL_UNSIGNED_INT, GL_FLOAT, GL_DOUBLE};
static const GLenum e_ntypes[] = {GL_BYTE, GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE};
static const GLenum e_itypes[] = {GL_UNSIGNED_BYTE, GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE};
static const GLenum e_ftypes[] = {GL_FLOAT, GL_DOUBLE};
static const GLenum e_interleaved[] = {GL_V2F, GL_V3F, GL_C4UB_V2F, GL_C4UB_V3F, GL_C3F_V3F,
    GL_N3F_V3F, GL_C4F_N3F_V3F, GL_T2F_V3F, GL_T4F_V4F, GL_T2F_C4UB_V3F, GL_T2F_C3F_V3F,
    GL_T2F_N3F_V3F, GL_T2F_C4F_N3F_V3F, GL_T4F_C4F_N3F_V4F};
static const GLenum e_idxtypes[] = {GL_UNSIGNED_BYTE, GL_UNSIGNED_SHORT, GL_UNSIGNED_INT};
static const GLenum e_buftarget[] = {GL_ARRAY_BUFFER, GL_ELEMENT_ARRAY_BUFFER};
static const GLenum e_usage[] = {GL_STREAM_DRAW, GL_STREAM_READ, GL_STREAM_COPY, GL_STATIC_DRAW,
    GL_STATIC_READ, GL_STATIC_COPY, GL_DYNAMIC_DRAW, GL_DYNAMIC_READ, GL_DYNAMIC_COPY};
static const GLenum e_access[] = {GL_READ_ONLY, GL_WRITE_ONLY, GL_READ_WRITE};
static const GLenum e_bufparam[] = {GL_BUFFER_SIZE, GL_BUFFER_USAGE, GL_BUFFER_ACCESS,
    GL_BUFFER_MAPPED};
static const GLenum e_bufpointer[] = {GL_BUFFER_MAP_POINTER};
static const GLenum e_query[] = {GL_SAMPLES_PASSED};
static const GLenum e_queryparam[] = {GL_QUERY_COUNTER_BITS, GL_CURRENT_QUERY};
static const GLenum e_queryobj[] = {GL_QUERY_RESULT, GL_QUERY_RESULT_AVAILABLE};
static const GLenum e_strings[] = {GL_VENDOR, GL_RENDERER, GL_VERSION, GL_EXTENSIONS};
static const GLenum e_pointers[] = {GL_VERTEX_ARRAY_POINTER, GL_NORMAL_ARRAY_POINTER,
    GL_COLOR_ARRAY_POINTER, GL_INDEX_ARRAY_POINTER, GL_TEXTURE_COORD_ARRAY_POINTER,
    GL_EDGE_FLAG_ARRAY_POINTER, GL_FEEDBACK_BUFFER_POINTER, GL_SELECTION_BUFFER_POINTER,
    GL_FOG_COORD_ARRAY_POINTER, GL_SECONDARY_COLOR_ARRAY_POINTER};
static const GLenum e_cmpfmt[] = {GL_COMPRESSED_RGB, GL_COMPRESSED_RGBA, GL_RGBA, 0x83F0, 0x83F3};
static const GLenum e_texunits[] = {GL_TEXTURE0, GL_TEXTURE1, GL_TEXTURE2, GL_TEXTURE3, GL_TEXTURE7,
    GL_TEXTURE31};
static const GLenum e_accum[] = {GL_ACCUM, GL_LOAD, GL_RETURN, GL_MULT, GL_ADD};
static const GLenum e_front[] = {GL_CW, GL_CCW};
static const GLenum e_shade[] = {GL_FLAT, GL_SMOOTH};
static const GLenum e_pointparam[] = {GL_POINT_SIZE_MIN, GL_POINT_SIZE_MAX,
    GL_POINT_FADE_THRESHOLD_SIZE, GL_POINT_DISTANCE_ATTENUATION};
static const GLenum e_clip[] = {GL_CLIP_PLANE0, GL_CLIP_PLANE1, GL_CLIP_PLANE5, GL_CLIP_PLANE0 + 6};
static const GLenum e_get[] = {GL_CURRENT_COLOR, GL_CURRENT_INDEX, GL_CURRENT_NORMAL,
    GL_CURRENT_TEXTURE_COORDS, GL_CURRENT_RASTER_COLOR, GL_CURRENT_RASTER_POSITION,
    GL_CURRENT_RASTER_POSITION_VALID, GL_CURRENT_RASTER_DISTANCE, GL_POINT_SIZE,
    GL_POINT_SIZE_RANGE, GL_LINE_WIDTH, GL_LINE_WIDTH_RANGE, GL_LIST_BASE, GL_LIST_INDEX,
    GL_LIST_MODE, GL_MAX_LIST_NESTING, GL_POLYGON_MODE, GL_EDGE_FLAG, GL_CULL_FACE_MODE,
    GL_FRONT_FACE, GL_LIGHT_MODEL_AMBIENT, GL_SHADE_MODEL, GL_COLOR_MATERIAL_FACE, GL_FOG_COLOR,
    GL_DEPTH_RANGE, GL_DEPTH_CLEAR_VALUE, GL_ACCUM_CLEAR_VALUE, GL_STENCIL_CLEAR_VALUE,
    GL_STENCIL_FUNC, GL_MATRIX_MODE, GL_VIEWPORT, GL_MODELVIEW_STACK_DEPTH,
    GL_PROJECTION_STACK_DEPTH, GL_TEXTURE_STACK_DEPTH, GL_MODELVIEW_MATRIX, GL_PROJECTION_MATRIX,
    GL_TEXTURE_MATRIX, GL_TRANSPOSE_MODELVIEW_MATRIX, GL_ATTRIB_STACK_DEPTH,
    GL_CLIENT_ATTRIB_STACK_DEPTH, GL_ALPHA_TEST_FUNC, GL_BLEND_DST, GL_LOGIC_OP_MODE,
    GL_DRAW_BUFFER, GL_READ_BUFFER, GL_SCISSOR_BOX, GL_COLOR_CLEAR_VALUE, GL_COLOR_WRITEMASK,
    GL_PIXEL_MAP_I_TO_I_SIZE, GL_PIXEL_MAP_R_TO_R_SIZE, GL_MAX_TEXTURE_SIZE, GL_MAX_3D_TEXTURE_SIZE,
    GL_MAX_CUBE_MAP_TEXTURE_SIZE, GL_MAX_VIEWPORT_DIMS, GL_MAX_EVAL_ORDER, GL_MAX_LIGHTS,
    GL_MAX_CLIP_PLANES, GL_MAX_PIXEL_MAP_TABLE, GL_MAX_NAME_STACK_DEPTH, GL_MAX_TEXTURE_UNITS,
    GL_SUBPIXEL_BITS, GL_RED_BITS, GL_DEPTH_BITS, GL_STENCIL_BITS, GL_ACCUM_RED_BITS,
    GL_NAME_STACK_DEPTH, GL_MAP1_GRID_DOMAIN, GL_MAP2_GRID_SEGMENTS, GL_FEEDBACK_BUFFER_SIZE,
    GL_SELECTION_BUFFER_SIZE, GL_TEXTURE_BINDING_2D, GL_TEXTURE_BINDING_CUBE_MAP,
    GL_ARRAY_BUFFER_BINDING, GL_VERTEX_ARRAY_SIZE, GL_VERTEX_ARRAY_STRIDE, GL_COLOR_ARRAY_TYPE,
    GL_ACTIVE_TEXTURE, GL_CLIENT_ACTIVE_TEXTURE, GL_COMPRESSED_TEXTURE_FORMATS,
    GL_NUM_COMPRESSED_TEXTURE_FORMATS, GL_ALIASED_POINT_SIZE_RANGE, GL_POINT_SIZE_MIN,
    GL_POINT_DISTANCE_ATTENUATION, GL_BLEND_COLOR, GL_BLEND_EQUATION, GL_ZOOM_X,
    GL_PACK_ALIGNMENT, GL_UNPACK_ROW_LENGTH, GL_MAX_ELEMENTS_VERTICES, GL_RENDER_MODE,
    GL_CURRENT_FOG_COORD, GL_CURRENT_SECONDARY_COLOR, GL_POLYGON_OFFSET_FACTOR,
    GL_SAMPLE_COVERAGE_VALUE, GL_LIGHT0, GL_TEXTURE_GEN_S, GL_AUX_BUFFERS, GL_DOUBLEBUFFER};

/* A pname for glGet*: a known one, or any value in the ranges where GL 1.x state lives. */
static GLenum gpname(Args *a)
{
    unsigned k = rt_below(a->s, 100);
    GLenum v;
    if (k < 60)
        v = e_get[rt_below(a->s, sizeof e_get / sizeof e_get[0])];
    else if (k < 80)
        v = e_caps[rt_below(a->s, sizeof e_caps / sizeof e_caps[0])];
    else if (k < 92)
        v = 0x0B00 + rt_below(a->s, 0x300);
    else
        v = 0x8000 + rt_below(a->s, 0x900);
    put(a, "0x%04X", v);
    return v;
}

/* A stride for vertex arrays: small and valid mostly, or negative. */
static GLsizei gstride(Args *a)
{
    static const GLsizei bad[] = {-1, INT_MIN, 1, 3};
    GLsizei v = (rt_next(a->s) & 7) ? (GLsizei)(rt_below(a->s, 9) * 4) : bad[rt_below(a->s, 4)];
    put(a, "%d", v);
    return v;
}

/* A component count of an array or map order: 1..4 mostly. */
static GLint gcomp(Args *a)
{
    GLint v = (rt_next(a->s) & 7) ? (GLint)rt_below(a->s, 4) + 1 : rt_int(a->s);
    put(a, "%d", v);
    return v;
}

/* A texture level: 0..3 mostly. */
static GLint glevel(Args *a)
{
    GLint v = (rt_next(a->s) & 7) ? (GLint)rt_below(a->s, 4) : rt_int(a->s);
    put(a, "%d", v);
    return v;
}

/* A border: 0 mostly, 1 sometimes, else anything. */
static GLint gborder(Args *a)
{
    unsigned k = rt_below(a->s, 10);
    GLint v = k < 7 ? 0 : k < 9 ? 1 : rt_int(a->s);
    put(a, "%d", v);
    return v;
}

/* A texture size: a power of two (with the border) mostly. */
static GLsizei gtexsize(Args *a)
{
    unsigned k = rt_below(a->s, 10);
    GLsizei v = k < 7 ? (GLsizei)1 << rt_below(a->s, 8) : k < 8 ? 0 : rt_int(a->s);
    put(a, "%d", v);
    return v;
}

/* A parameter value that may be an enum or a number. */
static GLint gparamval(Args *a, const GLenum *vals, unsigned n)
{
    GLint v = (rt_next(a->s) & 3) ? (GLint)vals[rt_below(a->s, n)] : rt_int(a->s);
    put(a, "%d", v);
    return v;
}
#define GPV(a, list) gparamval(a, list, sizeof list / sizeof list[0])

/* A glClear mask: buffer bits, or garbage. */
static GLbitfield gmask(Args *a)
{
    static const GLbitfield bits[] = {GL_COLOR_BUFFER_BIT, GL_DEPTH_BUFFER_BIT,
                                      GL_STENCIL_BUFFER_BIT, GL_ACCUM_BUFFER_BIT};
    GLbitfield v = 0;
    if (rt_next(a->s) & 7) {
        for (int i = 0; i < 4; i++)
            if (rt_next(a->s) & 1)
                v |= bits[i];
    } else
        v = (GLbitfield)rt_int(a->s);
    put(a, "0x%Xu", v);
    return v;
}

/* A glPushAttrib mask. */
static GLbitfield gattrib(Args *a)
{
    GLbitfield v = (rt_next(a->s) & 3) ? GL_ALL_ATTRIB_BITS & (GLbitfield)rt_next(a->s)
                                       : (rt_next(a->s) & 1) ? GL_ALL_ATTRIB_BITS : (GLbitfield)rt_int(a->s);
    put(a, "0x%Xu", v);
    return v;
}

/* An evaluator grid index: small ranges, sometimes extreme. */
static GLint ggrid(Args *a)
{
    GLint v = (rt_next(a->s) & 7) ? (GLint)rt_below(a->s, 40) - 4 : rt_int(a->s);
    put(a, "%d", v);
    return v;
}

/* A vertex index for glArrayElement and draw ranges: inside rt_arr. */
static GLint gvert(Args *a)
{
    GLint v = (GLint)rt_below(a->s, (rt_next(a->s) & 3) ? 64 : RT_ARR_VERTS);
    put(a, "%d", v);
    return v;
}

/* A draw count: small mostly, sometimes thousands, sometimes negative. */
static GLsizei gcount(Args *a)
{
    unsigned k = rt_below(a->s, 100);
    GLsizei v = k < 70 ? (GLsizei)rt_below(a->s, 64) : k < 95 ? (GLsizei)rt_below(a->s, RT_ARR_VERTS) : rt_int(a->s);
    put(a, "%d", v);
    return v;
}

/* ---- the call table ---- */

#define GO(a, NAME, CALL)                                                       \
    do {                                                                      \
        if (g_emit)                                                           \
            printf("%s(%.*s);\n", NAME, (int)(a)->len, (a)->text);            \
        else                                                                  \
            CALL;                                                             \
    } while (0)

typedef struct {
    const char *name;
    void (*gen)(Args *);
} Entry;
static Entry g_table[640];
static int g_entries;
/* Each call generator registers itself; main sorts the table by name, so the order does not
 * depend on the order constructors run in. */
#define REG(fn)                                                                \
    __attribute__((constructor)) static void reg_##fn(void)                  \
    {                                                                         \
        if (g_entries < 640) {                                                \
            g_table[g_entries].name = #fn;                                    \
            g_table[g_entries++].gen = c_##fn;                                 \
        }                                                                     \
    }

#define F0(fn) static void c_##fn(Args *a) { GO(a, #fn, fn()); } REG(fn)
#define F1(fn, g1) static void c_##fn(Args *a) { __typeof__(g1) x1 = g1; GO(a, #fn, fn(x1)); } REG(fn)
#define F2(fn, g1, g2) static void c_##fn(Args *a) { __typeof__(g1) x1 = g1; __typeof__(g2) x2 = g2; GO(a, #fn, fn(x1, x2)); } REG(fn)
#define F3(fn, g1, g2, g3) static void c_##fn(Args *a) { __typeof__(g1) x1 = g1; __typeof__(g2) x2 = g2; __typeof__(g3) x3 = g3; GO(a, #fn, fn(x1, x2, x3)); } REG(fn)
#define F4(fn, g1, g2, g3, g4) static void c_##fn(Args *a) { __typeof__(g1) x1 = g1; __typeof__(g2) x2 = g2; __typeof__(g3) x3 = g3; __typeof__(g4) x4 = g4; GO(a, #fn, fn(x1, x2, x3, x4)); } REG(fn)
#define F5(fn, g1, g2, g3, g4, g5) static void c_##fn(Args *a) { __typeof__(g1) x1 = g1; __typeof__(g2) x2 = g2; __typeof__(g3) x3 = g3; __typeof__(g4) x4 = g4; __typeof__(g5) x5 = g5; GO(a, #fn, fn(x1, x2, x3, x4, x5)); } REG(fn)
#define F6(fn, g1, g2, g3, g4, g5, g6) static void c_##fn(Args *a) { __typeof__(g1) x1 = g1; __typeof__(g2) x2 = g2; __typeof__(g3) x3 = g3; __typeof__(g4) x4 = g4; __typeof__(g5) x5 = g5; __typeof__(g6) x6 = g6; GO(a, #fn, fn(x1, x2, x3, x4, x5, x6)); } REG(fn)
#define F7(fn, g1, g2, g3, g4, g5, g6, g7) static void c_##fn(Args *a) { __typeof__(g1) x1 = g1; __typeof__(g2) x2 = g2; __typeof__(g3) x3 = g3; __typeof__(g4) x4 = g4; __typeof__(g5) x5 = g5; __typeof__(g6) x6 = g6; __typeof__(g7) x7 = g7; GO(a, #fn, fn(x1, x2, x3, x4, x5, x6, x7)); } REG(fn)
#define F8(fn, g1, g2, g3, g4, g5, g6, g7, g8) static void c_##fn(Args *a) { __typeof__(g1) x1 = g1; __typeof__(g2) x2 = g2; __typeof__(g3) x3 = g3; __typeof__(g4) x4 = g4; __typeof__(g5) x5 = g5; __typeof__(g6) x6 = g6; __typeof__(g7) x7 = g7; __typeof__(g8) x8 = g8; GO(a, #fn, fn(x1, x2, x3, x4, x5, x6, x7, x8)); } REG(fn)
#define F9(fn, g1, g2, g3, g4, g5, g6, g7, g8, g9) static void c_##fn(Args *a) { __typeof__(g1) x1 = g1; __typeof__(g2) x2 = g2; __typeof__(g3) x3 = g3; __typeof__(g4) x4 = g4; __typeof__(g5) x5 = g5; __typeof__(g6) x6 = g6; __typeof__(g7) x7 = g7; __typeof__(g8) x8 = g8; __typeof__(g9) x9 = g9; GO(a, #fn, fn(x1, x2, x3, x4, x5, x6, x7, x8, x9)); } REG(fn)
#define F10(fn, g1, g2, g3, g4, g5, g6, g7, g8, g9, g10) static void c_##fn(Args *a) { __typeof__(g1) x1 = g1; __typeof__(g2) x2 = g2; __typeof__(g3) x3 = g3; __typeof__(g4) x4 = g4; __typeof__(g5) x5 = g5; __typeof__(g6) x6 = g6; __typeof__(g7) x7 = g7; __typeof__(g8) x8 = g8; __typeof__(g9) x9 = g9; __typeof__(g10) x10 = g10; GO(a, #fn, fn(x1, x2, x3, x4, x5, x6, x7, x8, x9, x10)); } REG(fn)

/* output pointers, written down by name */
static GLint *out_i(Args *a) { put_text(a, "(GLint *)rt_buf"); return (GLint *)rt_buf; }
static GLuint *out_ui(Args *a) { put_text(a, "(GLuint *)rt_buf"); return (GLuint *)rt_buf; }
static GLfloat *out_f(Args *a) { put_text(a, "(GLfloat *)rt_buf"); return (GLfloat *)rt_buf; }
static GLdouble *out_d(Args *a) { put_text(a, "(GLdouble *)rt_buf"); return (GLdouble *)rt_buf; }
static GLboolean *out_b(Args *a) { put_text(a, "(GLboolean *)rt_buf"); return (GLboolean *)rt_buf; }
static void **out_p(Args *a) { put_text(a, "(void **)rt_buf"); return (void **)rt_buf; }

/* vertex-like families: FAM(name, T, draw, vec) makes name2..4 and their v forms */
#define FAM234(P, T, g, gv)                                                    \
    F2(P##2##T, g, g) F3(P##3##T, g, g, g) F4(P##4##T, g, g, g, g)           \
    F1(P##2##T##v, gv(a, 2)) F1(P##3##T##v, gv(a, 3)) F1(P##4##T##v, gv(a, 4))
#define FAM23(P, T, g, gv) F2(P##2##T, g, g) F3(P##3##T, g, g, g) F1(P##2##T##v, gv(a, 2)) F1(P##3##T##v, gv(a, 3))
#define FAM1234(P, T, g, gv) F1(P##1##T, g) F1(P##1##T##v, gv(a, 1)) FAM234(P, T, g, gv)
#define FAM34(P, T, g, gv) F3(P##3##T, g, g, g) F4(P##4##T, g, g, g, g) F1(P##3##T##v, gv(a, 3)) F1(P##4##T##v, gv(a, 4))
#define FAM3(P, T, g, gv) F3(P##3##T, g, g, g) F1(P##3##T##v, gv(a, 3))

FAM234(glVertex, d, gd(a), gdv) FAM234(glVertex, f, gf(a), gfv) FAM234(glVertex, i, gi(a), giv)
FAM234(glVertex, s, gs(a), gsv)
FAM234(glRasterPos, d, gd(a), gdv) FAM234(glRasterPos, f, gf(a), gfv) FAM234(glRasterPos, i, gi(a), giv)
FAM234(glRasterPos, s, gs(a), gsv)
FAM23(glWindowPos, d, gd(a), gdv) FAM23(glWindowPos, f, gf(a), gfv) FAM23(glWindowPos, i, gi(a), giv)
FAM23(glWindowPos, s, gs(a), gsv)
FAM1234(glTexCoord, d, gd(a), gdv) FAM1234(glTexCoord, f, gf(a), gfv) FAM1234(glTexCoord, i, gi(a), giv)
FAM1234(glTexCoord, s, gs(a), gsv)
FAM34(glColor, b, gb(a), gbv) FAM34(glColor, d, gd(a), gdv) FAM34(glColor, f, gf(a), gfv)
FAM34(glColor, i, gi(a), giv) FAM34(glColor, s, gs(a), gsv) FAM34(glColor, ub, gub(a), gubv)
FAM34(glColor, ui, gu(a), guiv) FAM34(glColor, us, gus(a), gusv)
FAM3(glSecondaryColor, b, gb(a), gbv) FAM3(glSecondaryColor, d, gd(a), gdv)
FAM3(glSecondaryColor, f, gf(a), gfv) FAM3(glSecondaryColor, i, gi(a), giv)
FAM3(glSecondaryColor, s, gs(a), gsv) FAM3(glSecondaryColor, ub, gub(a), gubv)
FAM3(glSecondaryColor, ui, gu(a), guiv) FAM3(glSecondaryColor, us, gus(a), gusv)
FAM3(glNormal, b, gb(a), gbv) FAM3(glNormal, d, gd(a), gdv) FAM3(glNormal, f, gf(a), gfv)
FAM3(glNormal, i, gi(a), giv) FAM3(glNormal, s, gs(a), gsv)
F1(glIndexd, gd(a)) F1(glIndexf, gf(a)) F1(glIndexi, gi(a)) F1(glIndexs, gs(a)) F1(glIndexub, gub(a))
F1(glIndexdv, gdv(a, 1)) F1(glIndexfv, gfv(a, 1)) F1(glIndexiv, giv(a, 1)) F1(glIndexsv, gsv(a, 1))
F1(glIndexubv, gubv(a, 1))
F1(glFogCoordd, gd(a)) F1(glFogCoordf, gf(a)) F1(glFogCoorddv, gdv(a, 1)) F1(glFogCoordfv, gfv(a, 1))
F1(glEdgeFlag, gbool(a)) F1(glEdgeFlagv, gubv(a, 1))
F2(glMultiTexCoord1d, GE(a, e_texunits), gd(a)) F2(glMultiTexCoord1f, GE(a, e_texunits), gf(a))
F2(glMultiTexCoord1i, GE(a, e_texunits), gi(a)) F2(glMultiTexCoord1s, GE(a, e_texunits), gs(a))
F3(glMultiTexCoord2d, GE(a, e_texunits), gd(a), gd(a)) F3(glMultiTexCoord2f, GE(a, e_texunits), gf(a), gf(a))
F3(glMultiTexCoord2i, GE(a, e_texunits), gi(a), gi(a)) F3(glMultiTexCoord2s, GE(a, e_texunits), gs(a), gs(a))
F4(glMultiTexCoord3d, GE(a, e_texunits), gd(a), gd(a), gd(a)) F4(glMultiTexCoord3f, GE(a, e_texunits), gf(a), gf(a), gf(a))
F4(glMultiTexCoord3i, GE(a, e_texunits), gi(a), gi(a), gi(a)) F4(glMultiTexCoord3s, GE(a, e_texunits), gs(a), gs(a), gs(a))
F5(glMultiTexCoord4d, GE(a, e_texunits), gd(a), gd(a), gd(a), gd(a))
F5(glMultiTexCoord4f, GE(a, e_texunits), gf(a), gf(a), gf(a), gf(a))
F5(glMultiTexCoord4i, GE(a, e_texunits), gi(a), gi(a), gi(a), gi(a))
F5(glMultiTexCoord4s, GE(a, e_texunits), gs(a), gs(a), gs(a), gs(a))
F2(glMultiTexCoord1dv, GE(a, e_texunits), gdv(a, 1)) F2(glMultiTexCoord1fv, GE(a, e_texunits), gfv(a, 1))
F2(glMultiTexCoord1iv, GE(a, e_texunits), giv(a, 1)) F2(glMultiTexCoord1sv, GE(a, e_texunits), gsv(a, 1))
F2(glMultiTexCoord2dv, GE(a, e_texunits), gdv(a, 2)) F2(glMultiTexCoord2fv, GE(a, e_texunits), gfv(a, 2))
F2(glMultiTexCoord2iv, GE(a, e_texunits), giv(a, 2)) F2(glMultiTexCoord2sv, GE(a, e_texunits), gsv(a, 2))
F2(glMultiTexCoord3dv, GE(a, e_texunits), gdv(a, 3)) F2(glMultiTexCoord3fv, GE(a, e_texunits), gfv(a, 3))
F2(glMultiTexCoord3iv, GE(a, e_texunits), giv(a, 3)) F2(glMultiTexCoord3sv, GE(a, e_texunits), gsv(a, 3))
F2(glMultiTexCoord4dv, GE(a, e_texunits), gdv(a, 4)) F2(glMultiTexCoord4fv, GE(a, e_texunits), gfv(a, 4))
F2(glMultiTexCoord4iv, GE(a, e_texunits), giv(a, 4)) F2(glMultiTexCoord4sv, GE(a, e_texunits), gsv(a, 4))
F4(glRectd, gd(a), gd(a), gd(a), gd(a)) F4(glRectf, gf(a), gf(a), gf(a), gf(a))
F4(glRecti, gi(a), gi(a), gi(a), gi(a)) F4(glRects, gs(a), gs(a), gs(a), gs(a))
F2(glRectdv, gdv(a, 2), gdv(a, 2)) F2(glRectfv, gfv(a, 2), gfv(a, 2)) F2(glRectiv, giv(a, 2), giv(a, 2))
F2(glRectsv, gsv(a, 2), gsv(a, 2))

F1(glBegin, GE(a, e_prims)) F0(glEnd)
F1(glEnable, GE(a, e_caps)) F1(glDisable, GE(a, e_caps)) F1(glIsEnabled, GE(a, e_caps))
F1(rt_EnableClientState, GE(a, e_client)) F1(rt_DisableClientState, GE(a, e_client))
F1(glClear, gmask(a))
F4(glClearColor, gf(a), gf(a), gf(a), gf(a)) F4(glClearAccum, gf(a), gf(a), gf(a), gf(a))
F1(glClearDepth, gd(a)) F1(glClearStencil, gi(a)) F1(glClearIndex, gf(a))
F4(glColorMask, gbool(a), gbool(a), gbool(a), gbool(a)) F1(glDepthMask, gbool(a))
F1(glStencilMask, gu(a)) F1(glIndexMask, gu(a))
F2(glAccum, GE(a, e_accum), gf(a))
F0(glFlush) F0(glFinish)
F4(glViewport, gi(a), gi(a), gz(a), gz(a)) F4(glScissor, gi(a), gi(a), gz(a), gz(a))
F2(glDepthRange, gd(a), gd(a))
F1(glMatrixMode, GE(a, e_matrix)) F0(glLoadIdentity) F0(glPushMatrix) F0(glPopMatrix)
F1(glLoadMatrixf, gfv(a, 16)) F1(glLoadMatrixd, gdv(a, 16)) F1(glMultMatrixf, gfv(a, 16))
F1(glMultMatrixd, gdv(a, 16)) F1(glLoadTransposeMatrixf, gfv(a, 16))
F1(glLoadTransposeMatrixd, gdv(a, 16)) F1(glMultTransposeMatrixf, gfv(a, 16))
F1(glMultTransposeMatrixd, gdv(a, 16))
F4(glRotatef, gf(a), gf(a), gf(a), gf(a)) F4(glRotated, gd(a), gd(a), gd(a), gd(a))
F3(glScalef, gf(a), gf(a), gf(a)) F3(glScaled, gd(a), gd(a), gd(a))
F3(glTranslatef, gf(a), gf(a), gf(a)) F3(glTranslated, gd(a), gd(a), gd(a))
F6(glFrustum, gd(a), gd(a), gd(a), gd(a), gd(a), gd(a)) F6(glOrtho, gd(a), gd(a), gd(a), gd(a), gd(a), gd(a))
F1(glActiveTexture, GE(a, e_texunits)) F1(glClientActiveTexture, GE(a, e_texunits))
F2(glClipPlane, GE(a, e_clip), gdv(a, 4)) F2(glGetClipPlane, GE(a, e_clip), out_d(a))

F3(glLightf, GE(a, e_lights), GE(a, e_lightparam), gf(a))
F3(glLighti, GE(a, e_lights), GE(a, e_lightparam), gi(a))
F3(glLightfv, GE(a, e_lights), GE(a, e_lightparam), gfv(a, 4))
F3(glLightiv, GE(a, e_lights), GE(a, e_lightparam), giv(a, 4))
F3(glGetLightfv, GE(a, e_lights), GE(a, e_lightparam), out_f(a))
F3(glGetLightiv, GE(a, e_lights), GE(a, e_lightparam), out_i(a))
F2(glLightModelf, GE(a, e_modelparam), gf(a)) F2(glLightModeli, GE(a, e_modelparam), gi(a))
F2(glLightModelfv, GE(a, e_modelparam), gfv(a, 4)) F2(glLightModeliv, GE(a, e_modelparam), giv(a, 4))
F3(glMaterialf, GE(a, e_faces), GE(a, e_matparam), gf(a))
F3(glMateriali, GE(a, e_faces), GE(a, e_matparam), gi(a))
F3(glMaterialfv, GE(a, e_faces), GE(a, e_matparam), gfv(a, 4))
F3(glMaterialiv, GE(a, e_faces), GE(a, e_matparam), giv(a, 4))
F3(glGetMaterialfv, GE(a, e_faces), GE(a, e_matparam), out_f(a))
F3(glGetMaterialiv, GE(a, e_faces), GE(a, e_matparam), out_i(a))
F2(glColorMaterial, GE(a, e_faces), GE(a, e_matparam))
F1(glShadeModel, GE(a, e_shade)) F1(glFrontFace, GE(a, e_front)) F1(glCullFace, GE(a, e_faces))
F2(glPolygonMode, GE(a, e_faces), GE(a, e_polymode)) F2(glPolygonOffset, gf(a), gf(a))
F1(glPointSize, gf(a)) F1(glLineWidth, gf(a)) F2(glLineStipple, gi(a), gus(a))
F2(glPointParameterf, GE(a, e_pointparam), gf(a)) F2(glPointParameteri, GE(a, e_pointparam), gi(a))
F2(glPointParameterfv, GE(a, e_pointparam), gfv(a, 3)) F2(glPointParameteriv, GE(a, e_pointparam), giv(a, 3))
F2(glFogf, GE(a, e_fogparam), gf(a)) F2(glFogi, GE(a, e_fogparam), GPV(a, e_fogparam))
F2(glFogfv, GE(a, e_fogparam), gfv(a, 4)) F2(glFogiv, GE(a, e_fogparam), giv(a, 4))
F2(glHint, GE(a, e_hints), GE(a, e_hintmodes))

F2(glAlphaFunc, GE(a, e_funcs), gf(a)) F1(glDepthFunc, GE(a, e_funcs))
F3(glStencilFunc, GE(a, e_funcs), gi(a), gu(a))
F3(glStencilOp, GE(a, e_stencilop), GE(a, e_stencilop), GE(a, e_stencilop))
F2(glBlendFunc, GE(a, e_blend), GE(a, e_blend))
F4(glBlendFuncSeparate, GE(a, e_blend), GE(a, e_blend), GE(a, e_blend), GE(a, e_blend))
F1(glBlendEquation, GE(a, e_blendeq)) F4(glBlendColor, gf(a), gf(a), gf(a), gf(a))
F1(glLogicOp, GE(a, e_logic)) F2(glSampleCoverage, gf(a), gbool(a))
F1(glDrawBuffer, GE(a, e_buffers)) F1(glReadBuffer, GE(a, e_buffers))

F2(glPixelStorei, GE(a, e_store), GPV(a, e_storevals))
F2(glPixelStoref, GE(a, e_store), gf(a))
F2(glPixelTransferi, GE(a, e_transfer), gi(a)) F2(glPixelTransferf, GE(a, e_transfer), gf(a))
F2(glPixelZoom, gf(a), gf(a))
F3(rt_PixelMapfv, GE(a, e_maps), gz(a), gkey(a)) F3(rt_PixelMapuiv, GE(a, e_maps), gz(a), gkey(a))
F3(rt_PixelMapusv, GE(a, e_maps), gz(a), gkey(a))
F5(rt_DrawPixels, gz(a), gz(a), GE(a, e_formats), GE(a, e_types), gkey(a))
F6(rt_ReadPixels, gi(a), gi(a), gz(a), gz(a), GE(a, e_formats), GE(a, e_types))
F5(glCopyPixels, gi(a), gi(a), gz(a), gz(a), GE(a, e_copytype))
F7(rt_Bitmap, gz(a), gz(a), gf(a), gf(a), gf(a), gf(a), gkey(a))
F1(rt_PolygonStipple, gkey(a)) F0(rt_GetPolygonStipple)

F8(rt_TexImage1D, GE(a, e_tex1), glevel(a), (GLint)GE(a, e_ifmts), gtexsize(a), gborder(a), GE(a, e_formats), GE(a, e_types), gkey(a))
F9(rt_TexImage2D, GE(a, e_tex2), glevel(a), (GLint)GE(a, e_ifmts), gtexsize(a), gtexsize(a), gborder(a), GE(a, e_formats), GE(a, e_types), gkey(a))
F10(rt_TexImage3D, GE(a, e_tex3), glevel(a), (GLint)GE(a, e_ifmts), gtexsize(a), gtexsize(a), gtexsize(a), gborder(a), GE(a, e_formats), GE(a, e_types), gkey(a))
F7(rt_TexSubImage1D, GE(a, e_tex1), glevel(a), gi(a), gz(a), GE(a, e_formats), GE(a, e_types), gkey(a))
F9(rt_TexSubImage2D, GE(a, e_tex2), glevel(a), gi(a), gi(a), gz(a), gz(a), GE(a, e_formats), GE(a, e_types), gkey(a))
static void c_rt_TexSubImage3D(Args *a)
{
    GLenum t = GE(a, e_tex3);
    GLint lv = glevel(a), x = gi(a), y = gi(a), z = gi(a);
    GLsizei w = gz(a), h = gz(a), d = gz(a);
    GLenum f = GE(a, e_formats), ty = GE(a, e_types);
    uint64_t k = gkey(a);
    GO(a, "rt_TexSubImage3D", rt_TexSubImage3D(t, lv, x, y, z, w, h, d, f, ty, k));
}
REG(rt_TexSubImage3D)
F7(glCopyTexImage1D, GE(a, e_tex1), glevel(a), GE(a, e_ifmts), gi(a), gi(a), gz(a), gborder(a))
F8(glCopyTexImage2D, GE(a, e_tex2), glevel(a), GE(a, e_ifmts), gi(a), gi(a), gz(a), gz(a), gborder(a))
F6(glCopyTexSubImage1D, GE(a, e_tex1), glevel(a), gi(a), gi(a), gi(a), gz(a))
F8(glCopyTexSubImage2D, GE(a, e_tex2), glevel(a), gi(a), gi(a), gi(a), gi(a), gz(a), gz(a))
F9(glCopyTexSubImage3D, GE(a, e_tex3), glevel(a), gi(a), gi(a), gi(a), gi(a), gi(a), gz(a), gz(a))
F8(rt_CompressedTexImage2D, GE(a, e_tex2), glevel(a), GE(a, e_cmpfmt), gtexsize(a), gtexsize(a), gborder(a), gz(a), gkey(a))
F7(rt_CompressedTexImage1D, GE(a, e_tex1), glevel(a), GE(a, e_cmpfmt), gtexsize(a), gborder(a), gz(a), gkey(a))
F9(rt_CompressedTexSubImage2D, GE(a, e_tex2), glevel(a), gi(a), gi(a), gz(a), gz(a), GE(a, e_cmpfmt), gz(a), gkey(a))
F4(rt_GetTexImage, GE(a, e_texget), glevel(a), GE(a, e_formats), GE(a, e_types))
F2(rt_GetCompressedTexImage, GE(a, e_texget), glevel(a))
F2(glBindTexture, GE(a, e_texbind), gname(a))
F1(rt_GenTextures, gz(a)) F2(rt_DeleteTextures, gz(a), gkey(a)) F1(glIsTexture, gname(a))
F2(rt_AreTexturesResident, gz(a), gkey(a)) F2(rt_PrioritizeTextures, gz(a), gkey(a))
F3(glTexParameteri, GE(a, e_texbind), GE(a, e_texparam), GPV(a, e_texvals))
F3(glTexParameterf, GE(a, e_texbind), GE(a, e_texparam), gf(a))
F3(glTexParameteriv, GE(a, e_texbind), GE(a, e_texparam), giv(a, 4))
F3(glTexParameterfv, GE(a, e_texbind), GE(a, e_texparam), gfv(a, 4))
F3(glGetTexParameteriv, GE(a, e_texbind), GE(a, e_texparam), out_i(a))
F3(glGetTexParameterfv, GE(a, e_texbind), GE(a, e_texparam), out_f(a))
F4(glGetTexLevelParameteriv, GE(a, e_texget), glevel(a), GE(a, e_levelparam), out_i(a))
F4(glGetTexLevelParameterfv, GE(a, e_texget), glevel(a), GE(a, e_levelparam), out_f(a))
F3(glTexEnvi, GE(a, e_envtarget), GE(a, e_envparam), GPV(a, e_envvals))
F3(glTexEnvf, GE(a, e_envtarget), GE(a, e_envparam), gf(a))
F3(glTexEnviv, GE(a, e_envtarget), GE(a, e_envparam), giv(a, 4))
F3(glTexEnvfv, GE(a, e_envtarget), GE(a, e_envparam), gfv(a, 4))
F3(glGetTexEnviv, GE(a, e_envtarget), GE(a, e_envparam), out_i(a))
F3(glGetTexEnvfv, GE(a, e_envtarget), GE(a, e_envparam), out_f(a))
F3(glTexGeni, GE(a, e_coords), GE(a, e_genparam), GPV(a, e_genvals))
F3(glTexGenf, GE(a, e_coords), GE(a, e_genparam), gf(a))
F3(glTexGend, GE(a, e_coords), GE(a, e_genparam), gd(a))
F3(glTexGeniv, GE(a, e_coords), GE(a, e_genparam), giv(a, 4))
F3(glTexGenfv, GE(a, e_coords), GE(a, e_genparam), gfv(a, 4))
F3(glTexGendv, GE(a, e_coords), GE(a, e_genparam), gdv(a, 4))
F3(glGetTexGeniv, GE(a, e_coords), GE(a, e_genparam), out_i(a))
F3(glGetTexGenfv, GE(a, e_coords), GE(a, e_genparam), out_f(a))
F3(glGetTexGendv, GE(a, e_coords), GE(a, e_genparam), out_d(a))

F4(rt_VertexPointer, gcomp(a), GE(a, e_vtypes), gstride(a), gkey(a))
F3(rt_NormalPointer, GE(a, e_ntypes), gstride(a), gkey(a))
F4(rt_ColorPointer, gcomp(a), GE(a, e_ctypes), gstride(a), gkey(a))
F4(rt_SecondaryColorPointer, gcomp(a), GE(a, e_ctypes), gstride(a), gkey(a))
F3(rt_IndexPointer, GE(a, e_itypes), gstride(a), gkey(a))
F3(rt_FogCoordPointer, GE(a, e_ftypes), gstride(a), gkey(a))
F2(rt_EdgeFlagPointer, gstride(a), gkey(a))
F4(rt_TexCoordPointer, gcomp(a), GE(a, e_vtypes), gstride(a), gkey(a))
F3(rt_InterleavedArrays, GE(a, e_interleaved), gstride(a), gkey(a))
F1(rt_ArrayElement, gvert(a))
F3(rt_DrawArrays, GE(a, e_prims), gvert(a), gcount(a))
F3(rt_MultiDrawArrays, GE(a, e_prims), gz(a), gkey(a))
F4(rt_DrawElements, GE(a, e_prims), gcount(a), GE(a, e_idxtypes), gkey(a))
F6(rt_DrawRangeElements, GE(a, e_prims), (GLuint)gvert(a), (GLuint)gvert(a), gcount(a), GE(a, e_idxtypes), gkey(a))
F4(rt_MultiDrawElements, GE(a, e_prims), GE(a, e_idxtypes), gz(a), gkey(a))
F1(glPushClientAttrib, gattrib(a)) F0(rt_PopClientAttrib)
F1(glPushAttrib, gattrib(a)) F0(glPopAttrib)

F2(glBindBuffer, GE(a, e_buftarget), gname(a))
F1(rt_GenBuffers, gz(a)) F2(rt_DeleteBuffers, gz(a), gkey(a)) F1(glIsBuffer, gname(a))
F4(rt_BufferData, GE(a, e_buftarget), (GLsizeiptr)gcount(a), GE(a, e_usage), gkey(a))
F4(rt_BufferSubData, GE(a, e_buftarget), (GLintptr)gi(a), (GLsizeiptr)gcount(a), gkey(a))
F3(rt_GetBufferSubData, GE(a, e_buftarget), (GLintptr)gi(a), (GLsizeiptr)gcount(a))
F4(rt_MapBuffer, GE(a, e_buftarget), GE(a, e_access), gbool(a), gkey(a))
F1(glUnmapBuffer, GE(a, e_buftarget))
F3(glGetBufferParameteriv, GE(a, e_buftarget), GE(a, e_bufparam), out_i(a))
F3(glGetBufferPointerv, GE(a, e_buftarget), GE(a, e_bufpointer), out_p(a))

F1(rt_GenQueries, gz(a)) F2(rt_DeleteQueries, gz(a), gkey(a)) F1(glIsQuery, gname(a))
F2(glBeginQuery, GE(a, e_query), gname(a)) F1(glEndQuery, GE(a, e_query))
F3(glGetQueryiv, GE(a, e_query), GE(a, e_queryparam), out_i(a))
F3(glGetQueryObjectiv, gname(a), GE(a, e_queryobj), out_i(a))
F3(glGetQueryObjectuiv, gname(a), GE(a, e_queryobj), out_ui(a))

F6(rt_Map1f, GE(a, e_map1), gf(a), gf(a), gcomp(a), gcomp(a), gkey(a))
F6(rt_Map1d, GE(a, e_map1), gd(a), gd(a), gcomp(a), gcomp(a), gkey(a))
F10(rt_Map2f, GE(a, e_map2), gf(a), gf(a), gcomp(a), gcomp(a), gf(a), gf(a), gcomp(a), gcomp(a), gkey(a))
F10(rt_Map2d, GE(a, e_map2), gd(a), gd(a), gcomp(a), gcomp(a), gd(a), gd(a), gcomp(a), gcomp(a), gkey(a))
F3(glGetMapfv, GE(a, e_map1), GE(a, e_mapquery), out_f(a))
F3(glGetMapdv, GE(a, e_map2), GE(a, e_mapquery), out_d(a))
F3(glGetMapiv, GE(a, e_map2), GE(a, e_mapquery), out_i(a))
F3(glMapGrid1f, ggrid(a), gf(a), gf(a)) F3(glMapGrid1d, ggrid(a), gd(a), gd(a))
F6(glMapGrid2f, ggrid(a), gf(a), gf(a), ggrid(a), gf(a), gf(a))
F6(glMapGrid2d, ggrid(a), gd(a), gd(a), ggrid(a), gd(a), gd(a))
F1(glEvalCoord1f, gf(a)) F1(glEvalCoord1d, gd(a)) F2(glEvalCoord2f, gf(a), gf(a))
F2(glEvalCoord2d, gd(a), gd(a)) F1(glEvalCoord1fv, gfv(a, 1)) F1(glEvalCoord1dv, gdv(a, 1))
F1(glEvalCoord2fv, gfv(a, 2)) F1(glEvalCoord2dv, gdv(a, 2))
F1(glEvalPoint1, ggrid(a)) F2(glEvalPoint2, ggrid(a), ggrid(a))
F3(rt_EvalMesh1, GE(a, e_meshmode), ggrid(a), ggrid(a))
F5(rt_EvalMesh2, GE(a, e_meshmode), ggrid(a), ggrid(a), ggrid(a), ggrid(a))

F1(rt_SelectBuffer, gz(a)) F2(rt_FeedbackBuffer, gz(a), GE(a, e_fbtype))
F1(glRenderMode, GE(a, e_rendermode)) F0(glInitNames) F1(glPushName, gname(a)) F0(glPopName)
F1(glLoadName, gname(a)) F1(glPassThrough, gf(a))

F2(rt_NewList, gname(a), GE(a, e_listmode)) F0(rt_EndList) F1(rt_CallList, gname(a))
F3(rt_CallLists, gz(a), GE(a, e_listtype), gkey(a)) F2(rt_DeleteLists, gname(a), gz(a))
F1(glGenLists, gz(a)) F1(glIsList, gname(a)) F1(rt_ListBase, gname(a))

F2(glGetIntegerv, gpname(a), out_i(a)) F2(glGetFloatv, gpname(a), out_f(a))
F2(glGetDoublev, gpname(a), out_d(a)) F2(glGetBooleanv, gpname(a), out_b(a))
F2(glGetPointerv, GE(a, e_pointers), out_p(a))
F2(glGetPixelMapfv, GE(a, e_maps), out_f(a)) F2(glGetPixelMapuiv, GE(a, e_maps), out_ui(a))
F2(glGetPixelMapusv, GE(a, e_maps), (GLushort *)out_ui(a))
F1(rt_GetString, GE(a, e_strings)) F0(glGetError)

#ifdef RT_GLX
F2(rt_glx, (unsigned)gz(a), gkey(a))
#else
F2(rt_osmesa, (unsigned)gz(a), gkey(a))
#endif

/* ---- weights ---- */

typedef struct {
    const char *name;
    unsigned plain, lists; /* weight without and with --lists (every other entry: 1) */
} Weight;

static const Weight g_weights[] = {
    {"glBegin", 12, 12}, {"glEnd", 12, 12}, {"glGetError", 6, 6}, {"glEnable", 6, 6},
    {"glDisable", 3, 3}, {"rt_DrawArrays", 4, 4}, {"rt_DrawElements", 4, 4},
    {"rt_ArrayElement", 4, 4}, {"rt_EnableClientState", 4, 4}, {"rt_VertexPointer", 3, 3},
    {"rt_TexImage2D", 3, 3}, {"glBindTexture", 3, 3}, {"rt_DrawPixels", 2, 2},
    {"rt_Bitmap", 2, 2}, {"glCopyPixels", 2, 2}, {"rt_NewList", 1, 30}, {"rt_EndList", 1, 30},
    {"rt_CallList", 1, 30}, {"rt_CallLists", 1, 10}, {"rt_ListBase", 1, 3},
    {"rt_DeleteLists", 1, 3}, {"glGenLists", 1, 3}, {"rt_osmesa", 1, 1}, {"rt_glx", 8, 8},
};

static unsigned weight_of(const char *name, int lists)
{
    for (unsigned i = 0; i < sizeof g_weights / sizeof g_weights[0]; i++)
        if (!strcmp(g_weights[i].name, name))
            return lists ? g_weights[i].lists : g_weights[i].plain;
    return 1;
}

static int by_name(const void *x, const void *y)
{
    return strcmp(((const Entry *)x)->name, ((const Entry *)y)->name);
}

/* ---- main ---- */

static void usage(void)
{
    fprintf(stderr, "usage: fuzz [--seed S] [--calls N] [--lists] [--keep FILE] [--emit-c [--standalone]] "
                    "[--list-calls]\n");
    exit(2);
}

/* Prints rt.h (and rt_glx.h) whole, so the emitted program needs no file of the fuzzer. */
static void emit_file(const char *path)
{
    FILE *f = fopen(path, "r");
    char line[4096];
    if (!f) {
        fprintf(stderr, "fuzz: cannot read %s\n", path);
        exit(2);
    }
    while (fgets(line, sizeof line, f)) {
        if (!strncmp(line, "#include \"", 10))
            continue;
        fputs(line, stdout);
    }
    fclose(f);
}

int main(int argc, char **argv)
{
    unsigned long long seed = 1;
    long calls = 1000;
    int lists = 0, list_calls = 0, standalone = 0;
    const char *keep = NULL;
    unsigned char *kept = NULL;
    unsigned *cum;
    unsigned total = 0;
    for (int i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--seed") && i + 1 < argc)
            seed = strtoull(argv[++i], NULL, 0);
        else if (!strcmp(argv[i], "--calls") && i + 1 < argc)
            calls = strtol(argv[++i], NULL, 0);
        else if (!strcmp(argv[i], "--lists"))
            lists = 1;
        else if (!strcmp(argv[i], "--keep") && i + 1 < argc)
            keep = argv[++i];
        else if (!strcmp(argv[i], "--emit-c"))
            g_emit = 1;
        else if (!strcmp(argv[i], "--standalone"))
            standalone = 1;
        else if (!strcmp(argv[i], "--list-calls"))
            list_calls = 1;
        else
            usage();
    }
    if (calls < 0 || calls > 100000000)
        usage();
    qsort(g_table, (size_t)g_entries, sizeof g_table[0], by_name);
    if (list_calls) {
        for (int e = 0; e < g_entries; e++)
            printf("%s\n", g_table[e].name);
        return 0;
    }
    cum = (unsigned *)malloc(sizeof *cum * (size_t)g_entries);
    if (!cum)
        return 3;
    for (int e = 0; e < g_entries; e++) {
        total += weight_of(g_table[e].name, lists);
        cum[e] = total;
    }
    if (keep) {
        FILE *f = fopen(keep, "r");
        long v;
        if (!f) {
            fprintf(stderr, "fuzz: cannot read %s\n", keep);
            return 2;
        }
        kept = (unsigned char *)calloc((size_t)calls + 1, 1);
        if (!kept)
            return 3;
        while (fscanf(f, "%ld", &v) == 1)
            if (v >= 0 && v < calls)
                kept[v] = 1;
        fclose(f);
    }
    if (g_emit) {
        printf("/* A reproducer printed by tests/fuzz/fuzz --emit-c: seed %llu, %ld calls%s%s.\n"
               " * Build: cc -std=gnu99 -I tests/fuzz THIS.c %s -lm; it must exit 0 with no \"panicked at\" on stderr. */\n",
               seed, calls, lists ? ", --lists" : "", keep ? ", the calls of a --keep file" : "",
#ifdef RT_GLX
               "-lGL -lX11"
#else
               "-lOSMesa"
#endif
        );
#ifdef RT_GLX
        printf("#define RT_GLX 1\n");
#endif
        if (standalone) {
            emit_file(FUZZ_DIR "/rt.h");
#ifdef RT_GLX
            emit_file(FUZZ_DIR "/rt_glx.h");
#endif
        } else {
            printf("#include \"rt.h\"\n");
#ifdef RT_GLX
            printf("#include \"rt_glx.h\"\n");
#endif
            printf("RT_REQUIRE_GENERATION(%d);\n", RT_GENERATION);
        }
        printf("int main(void)\n{\n    rt_setup();\n");
    } else
        rt_setup();
    for (long i = 0; i < calls; i++) {
        uint64_t s = rt_key(seed, (uint64_t)i);
        unsigned pick;
        int lo = 0, hi = g_entries - 1;
        Args a;
        struct timespec t0, t1;
        double secs;
        if (kept && !kept[i])
            continue;
        a.s = &s;
        a.len = 0;
        a.n = 0;
        a.text[0] = 0;
        pick = (unsigned)(rt_next(&s) % total);
        while (lo < hi) {
            int mid = (lo + hi) / 2;
            if (cum[mid] > pick)
                hi = mid;
            else
                lo = mid + 1;
        }
        if (g_emit) {
            printf("    /* %ld */ rt_tick(); ", i);
            g_table[lo].gen(&a);
            continue;
        }
        rt_tick();
        clock_gettime(CLOCK_MONOTONIC, &t0);
        g_table[lo].gen(&a);
        clock_gettime(CLOCK_MONOTONIC, &t1);
        secs = (double)(t1.tv_sec - t0.tv_sec) + (double)(t1.tv_nsec - t0.tv_nsec) / 1e9;
        if (secs > 0.25)
            fprintf(stderr, "fuzz: call %ld (%s) took %.2f s\n", i, g_table[lo].name, secs);
    }
    if (g_emit) {
        printf("    return rt_finish();\n}\n");
        return 0;
    }
    rt_finish();
    fprintf(stderr, "fuzz: done, seed %llu, %ld calls, cost %.0f\n", seed, calls, rt_total);
    return 0;
}
