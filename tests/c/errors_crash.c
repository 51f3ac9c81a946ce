/* errors_crash: nothing a caller passes crashes the library (issue 2; OpenGL 1.5 section 2.5).
 * NULL for every pointer argument of the GL 1.5 entry points, sizes that no memory holds
 * (glTexImage2D of 2^30 x 2^30, glBufferData of SIZE_MAX/2, glGenLists(INT_MAX)), and NaN and
 * infinite floats in every float argument, followed by drawing with that state.
 *
 * Calls that Mesa survives run on both implementations and their errors go to the query file.
 * Calls that crash Mesa (most NULL vectors: its entry points trust them) or take it minutes
 * run only on luz (GL_VENDOR "luz"): the program checks their error itself (a NULL where data
 * is needed is GL_INVALID_VALUE, an absurd size GL_OUT_OF_MEMORY or GL_INVALID_VALUE) and
 * writes the number of unexpected errors, 0 on Mesa, to the query file. Surviving is the test:
 * a crash is a failure of the run. The picture is cleared at the end: NaN pictures are not
 * specified.
 */
#define _DEFAULT_SOURCE 1 /* MAP_ANONYMOUS under -std=c99 */
#include "common.h"
#include <limits.h>
#include <stdint.h>
#include <sys/mman.h>
#include <unistd.h>

#define ANY -1
static int on_luz, unexpected, luz_only_run;

/* both implementations: record the error */
#define T(label, call)                                                                             \
    do {                                                                                           \
        call;                                                                                      \
        q_err(label);                                                                              \
    } while (0)

/* luz only: check the error against `want` (ANY: any error or none) */
#define L(label, want, call)                                                                       \
    do {                                                                                           \
        if (on_luz) {                                                                              \
            GLenum e_;                                                                             \
            call;                                                                                  \
            e_ = glGetError();                                                                     \
            luz_only_run++;                                                                        \
            if ((want) != ANY && e_ != (GLenum)(want)) {                                           \
                unexpected++;                                                                      \
                fprintf(stderr, "errors_crash: %s: error 0x%04x, expected 0x%04x\n", label,       \
                        (unsigned)e_, (unsigned)(want));                                           \
            }                                                                                      \
        }                                                                                          \
    } while (0)

#define V GL_INVALID_VALUE
#define NONE GL_NO_ERROR

static void draw_things(void)
{
    static const GLfloat tri[9] = {-0.5f, -0.5f, 0, 0.5f, -0.5f, 0, 0, 0.5f, 0};
    glBegin(GL_TRIANGLES);
    glVertex3fv(tri);
    glVertex3fv(tri + 3);
    glVertex3fv(tri + 6);
    glEnd();
    glBegin(GL_LINES);
    glVertex2f(-0.9f, -0.9f);
    glVertex2f(0.9f, 0.8f);
    glEnd();
    glBegin(GL_POINTS);
    glVertex2f(0.1f, 0.2f);
    glEnd();
}

int main(int argc, char **argv)
{
    const float nan = NAN, inf = INFINITY;
    const GLubyte *vendor;
    GLfloat fv[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    GLfloat nanv[16], infv[16];
    GLdouble nand[16];
    GLuint buf, tex, ebuf;
    GLubyte pix[64];
    GLushort idx[3] = {0, 1, 2};
    int i;
    tc_begin(argc, argv);
    vendor = glGetString(GL_VENDOR);
    on_luz = vendor && strcmp((const char *)vendor, "luz") == 0;
    for (i = 0; i < 16; i++) {
        nanv[i] = nan;
        infv[i] = (i & 1) ? -inf : inf;
        nand[i] = nan;
    }
    memset(pix, 0x55, sizeof pix);
    glGenTextures(1, &tex);
    glGenBuffers(1, &buf);
    glGenBuffers(1, &ebuf);
    q_err("setup");

    /* ---- NULL where the command reads or writes data ---- */
    L("Vertex2fv", V, glVertex2fv(NULL));
    L("Vertex3dv", V, glVertex3dv(NULL));
    L("Vertex4iv", V, glVertex4iv(NULL));
    L("Vertex2sv", V, glVertex2sv(NULL));
    L("Normal3fv", V, glNormal3fv(NULL));
    L("Normal3bv", V, glNormal3bv(NULL));
    L("Color3fv", V, glColor3fv(NULL));
    L("Color4ubv", V, glColor4ubv(NULL));
    L("Color4dv", V, glColor4dv(NULL));
    L("Color3uiv", V, glColor3uiv(NULL));
    L("SecondaryColor3fv", V, glSecondaryColor3fv(NULL));
    L("SecondaryColor3ubv", V, glSecondaryColor3ubv(NULL));
    L("TexCoord1fv", V, glTexCoord1fv(NULL));
    L("TexCoord2dv", V, glTexCoord2dv(NULL));
    L("TexCoord4sv", V, glTexCoord4sv(NULL));
    L("MultiTexCoord2fv", V, glMultiTexCoord2fv(GL_TEXTURE0, NULL));
    L("MultiTexCoord4iv", V, glMultiTexCoord4iv(GL_TEXTURE1, NULL));
    L("FogCoordfv", V, glFogCoordfv(NULL));
    L("FogCoorddv", V, glFogCoorddv(NULL));
    L("EdgeFlagv", V, glEdgeFlagv(NULL));
    L("Indexfv", V, glIndexfv(NULL));
    L("Indexubv", V, glIndexubv(NULL));
    L("Rectfv", V, glRectfv(NULL, fv));
    L("Rectiv", V, glRectiv((const GLint *)pix, NULL));
    L("RasterPos3fv", ANY, glRasterPos3fv(NULL));
    L("WindowPos2fv", ANY, glWindowPos2fv(NULL));
    L("EvalCoord1fv", ANY, glEvalCoord1fv(NULL));
    L("Vertex3fv inside Begin", V, (glBegin(GL_TRIANGLES), glVertex3fv(NULL), glEnd()));
    L("Color3fv inside Begin", V, (glBegin(GL_TRIANGLES), glColor3fv(NULL), glEnd()));
    L("Materialfv inside Begin", V, (glBegin(GL_TRIANGLES), glMaterialfv(GL_FRONT, GL_AMBIENT, NULL), glEnd()));
    L("LoadMatrixf", V, glLoadMatrixf(NULL));
    L("LoadMatrixd", V, glLoadMatrixd(NULL));
    L("MultMatrixf", V, glMultMatrixf(NULL));
    L("MultMatrixd", V, glMultMatrixd(NULL));
    L("LoadTransposeMatrixf", V, glLoadTransposeMatrixf(NULL));
    L("MultTransposeMatrixd", V, glMultTransposeMatrixd(NULL));
    L("ClipPlane", V, glClipPlane(GL_CLIP_PLANE0, NULL));
    L("GetClipPlane", V, glGetClipPlane(GL_CLIP_PLANE0, NULL));
    L("Lightfv", V, glLightfv(GL_LIGHT0, GL_AMBIENT, NULL));
    L("Lightiv", V, glLightiv(GL_LIGHT0, GL_POSITION, NULL));
    L("LightModelfv", V, glLightModelfv(GL_LIGHT_MODEL_AMBIENT, NULL));
    L("LightModeliv", V, glLightModeliv(GL_LIGHT_MODEL_TWO_SIDE, NULL));
    L("Materialfv", V, glMaterialfv(GL_FRONT, GL_DIFFUSE, NULL));
    L("Materialiv", V, glMaterialiv(GL_BACK, GL_SHININESS, NULL));
    L("GetLightfv", V, glGetLightfv(GL_LIGHT0, GL_AMBIENT, NULL));
    L("GetLightiv", V, glGetLightiv(GL_LIGHT0, GL_SPOT_CUTOFF, NULL));
    L("GetMaterialfv", V, glGetMaterialfv(GL_FRONT, GL_AMBIENT, NULL));
    L("GetMaterialiv", V, glGetMaterialiv(GL_FRONT, GL_SHININESS, NULL));
    L("Fogfv", V, glFogfv(GL_FOG_COLOR, NULL));
    L("Fogiv", V, glFogiv(GL_FOG_MODE, NULL));
    L("PointParameterfv", V, glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, NULL));
    L("PointParameteriv", V, glPointParameteriv(GL_POINT_SIZE_MIN, NULL));
    L("PolygonStipple", V, glPolygonStipple(NULL));
    L("GetPolygonStipple", V, glGetPolygonStipple(NULL));
    L("TexEnvfv", V, glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, NULL));
    L("TexEnviv", V, glTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, NULL));
    L("GetTexEnvfv", V, glGetTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, NULL));
    L("GetTexEnviv", V, glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, NULL));
    L("TexGenfv", V, glTexGenfv(GL_S, GL_OBJECT_PLANE, NULL));
    L("TexGeniv", V, glTexGeniv(GL_T, GL_TEXTURE_GEN_MODE, NULL));
    L("TexGendv", V, glTexGendv(GL_R, GL_EYE_PLANE, NULL));
    L("GetTexGenfv", V, glGetTexGenfv(GL_S, GL_OBJECT_PLANE, NULL));
    L("GetTexGeniv", V, glGetTexGeniv(GL_S, GL_TEXTURE_GEN_MODE, NULL));
    L("GetTexGendv", V, glGetTexGendv(GL_S, GL_EYE_PLANE, NULL));
    L("TexParameterfv", V, glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, NULL));
    L("TexParameteriv", V, glTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, NULL));
    L("GetTexParameterfv", V, glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, NULL));
    L("GetTexParameteriv", V, glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, NULL));
    L("GetTexLevelParameterfv", V, glGetTexLevelParameterfv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, NULL));
    L("GetTexLevelParameteriv", V, glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, NULL));
    L("GenTextures", V, glGenTextures(2, NULL));
    L("DeleteTextures", V, glDeleteTextures(2, NULL));
    L("AreTexturesResident names", V, (void)glAreTexturesResident(1, NULL, (GLboolean *)pix));
    L("AreTexturesResident residences", V, (void)glAreTexturesResident(1, &tex, NULL));
    L("PrioritizeTextures", V, glPrioritizeTextures(1, &tex, NULL));
    L("PrioritizeTextures names", V, glPrioritizeTextures(1, NULL, fv));
    L("GetBooleanv", V, glGetBooleanv(GL_LIGHTING, NULL));
    L("GetIntegerv", V, glGetIntegerv(GL_VIEWPORT, NULL));
    L("GetFloatv", V, glGetFloatv(GL_MODELVIEW_MATRIX, NULL));
    L("GetDoublev", V, glGetDoublev(GL_DEPTH_RANGE, NULL));
    L("GetPointerv", V, glGetPointerv(GL_VERTEX_ARRAY_POINTER, NULL));
    L("ReadPixels", V, glReadPixels(0, 0, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE, NULL));
    L("CallLists", V, glCallLists(3, GL_UNSIGNED_BYTE, NULL));
    L("GenBuffers", V, glGenBuffers(2, NULL));
    L("DeleteBuffers", V, glDeleteBuffers(2, NULL));
    L("MultiDrawArrays first", V, glMultiDrawArrays(GL_TRIANGLES, NULL, (const GLsizei *)pix, 1));
    L("MultiDrawElements count", V, glMultiDrawElements(GL_TRIANGLES, NULL, GL_UNSIGNED_BYTE, NULL, 1));
    L("DrawPixels", ANY, glDrawPixels(2, 2, GL_RGBA, GL_UNSIGNED_BYTE, NULL));
    L("Bitmap", ANY, glBitmap(8, 8, 0, 0, 1, 1, NULL));
    L("PixelMapfv", ANY, glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 2, NULL));
    L("GetPixelMapfv", ANY, glGetPixelMapfv(GL_PIXEL_MAP_R_TO_R, NULL));
    L("Map1f", ANY, glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 2, NULL));
    L("GetMapfv", ANY, glGetMapfv(GL_MAP1_VERTEX_3, GL_ORDER, NULL));
    L("SelectBuffer", ANY, glSelectBuffer(4, NULL));
    L("FeedbackBuffer", ANY, glFeedbackBuffer(4, GL_2D, NULL));
    L("GenQueries", ANY, glGenQueries(1, NULL));
    L("GetQueryiv", ANY, glGetQueryiv(GL_SAMPLES_PASSED, GL_CURRENT_QUERY, NULL));
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, pix);
    q_err("TexImage2D 2x2");
    L("GetTexImage", ANY, glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL));
    L("TexSubImage2D", ANY, glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, NULL));
    L("TexSubImage1D", ANY, glTexSubImage1D(GL_TEXTURE_1D, 0, 0, 1, GL_RGBA, GL_UNSIGNED_BYTE, NULL));
    L("CompressedTexImage2D", ANY, glCompressedTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, 16, NULL));
    L("GetCompressedTexImage", ANY, glGetCompressedTexImage(GL_TEXTURE_2D, 0, NULL));
    glBindBuffer(GL_ARRAY_BUFFER, buf);
    glBufferData(GL_ARRAY_BUFFER, 64, NULL, GL_DYNAMIC_DRAW);
    q_err("BufferData NULL data (allowed)");
    L("BufferSubData", V, glBufferSubData(GL_ARRAY_BUFFER, 0, 16, NULL));
    L("GetBufferSubData", V, glGetBufferSubData(GL_ARRAY_BUFFER, 0, 16, NULL));
    L("GetBufferParameteriv", V, glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_SIZE, NULL));
    L("GetBufferPointerv", V, glGetBufferPointerv(GL_ARRAY_BUFFER, GL_BUFFER_MAP_POINTER, NULL));
    glBindBuffer(GL_ARRAY_BUFFER, 0);

    /* NULL that the spec allows: array pointers (an offset of 0), image data (undefined
     * contents), buffer data; drawing from NULL client arrays is the caller's fault, so the
     * arrays stay disabled, except through a buffer object */
    T("VertexPointer NULL", glVertexPointer(3, GL_FLOAT, 0, NULL));
    T("NormalPointer NULL", glNormalPointer(GL_FLOAT, 0, NULL));
    T("ColorPointer NULL", glColorPointer(4, GL_FLOAT, 0, NULL));
    T("SecondaryColorPointer NULL", glSecondaryColorPointer(3, GL_FLOAT, 0, NULL));
    T("TexCoordPointer NULL", glTexCoordPointer(2, GL_FLOAT, 0, NULL));
    T("IndexPointer NULL", glIndexPointer(GL_FLOAT, 0, NULL));
    T("EdgeFlagPointer NULL", glEdgeFlagPointer(0, NULL));
    T("FogCoordPointer NULL", glFogCoordPointer(GL_FLOAT, 0, NULL));
    T("InterleavedArrays NULL", glInterleavedArrays(GL_T2F_C4F_N3F_V3F, 0, NULL));
    glDisableClientState(GL_VERTEX_ARRAY);
    glDisableClientState(GL_NORMAL_ARRAY);
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_TEXTURE_COORD_ARRAY);
    T("TexImage2D NULL", glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL));
    T("TexImage1D NULL", glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL));
    T("TexImage3D NULL", glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 2, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL));
    L("DrawElements NULL indices, no buffer", ANY, glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_SHORT, NULL));
    L("DrawRangeElements NULL indices, no buffer", ANY, glDrawRangeElements(GL_TRIANGLES, 0, 2, 3, GL_UNSIGNED_SHORT, NULL));
    /* through buffer objects that are too short */
    glBindBuffer(GL_ARRAY_BUFFER, buf);
    glBufferData(GL_ARRAY_BUFFER, 36, fv, GL_STATIC_DRAW);
    glVertexPointer(3, GL_FLOAT, 0, NULL);
    glEnableClientState(GL_VERTEX_ARRAY);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ebuf);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, 6, idx, GL_STATIC_DRAW);
    q_err("short buffers");
    T("DrawElements from a buffer", glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_SHORT, NULL));
    L("DrawElements past the element buffer", ANY, glDrawElements(GL_TRIANGLES, 3000, GL_UNSIGNED_SHORT, NULL));
    L("DrawElements INT_MAX from the element buffer", ANY, glDrawElements(GL_TRIANGLES, INT_MAX, GL_UNSIGNED_INT, (void *)(uintptr_t)4));
    L("DrawArrays past the vertex buffer", ANY, glDrawArrays(GL_TRIANGLES, 0, 3000));
    L("DrawArrays INT_MAX from the vertex buffer", ANY, glDrawArrays(GL_POINTS, 0, INT_MAX));
    L("DrawArrays first INT_MAX", ANY, glDrawArrays(GL_POINTS, INT_MAX, INT_MAX));
    L("ArrayElement past the vertex buffer", ANY, glArrayElement(1 << 30));
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
    glDisableClientState(GL_VERTEX_ARRAY);
    L("DrawArrays INT_MAX, no arrays", ANY, glDrawArrays(GL_POINTS, 0, INT_MAX));

    /* ---- absurd sizes ---- */
    L("TexImage2D 2^30 x 2^30", V, glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1 << 30, 1 << 30, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL));
    L("TexImage2D INT_MAX x 1", V, glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, INT_MAX, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL));
    L("TexImage1D 2^30", V, glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 1 << 30, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL));
    T("TexImage3D 2^20 cubed", glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 1 << 20, 1 << 20, 1 << 20, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL));
    L("TexImage2D proxy 2^30", NONE, glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA, 1 << 30, 1 << 30, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL));
    q_texlevel("proxy width", GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_WIDTH);
    T("TexSubImage2D 2^30 wide", glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 1 << 30, 1 << 30, GL_RGBA, GL_UNSIGNED_BYTE, pix));
    T("CopyTexImage2D 2^30", glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 0, 0, 1 << 30, 1 << 30, 0));
    glBindBuffer(GL_ARRAY_BUFFER, buf);
    T("BufferData SIZE_MAX/2", glBufferData(GL_ARRAY_BUFFER, (GLsizeiptr)(SIZE_MAX / 2), NULL, GL_STATIC_DRAW));
    T("BufferData 2^40", glBufferData(GL_ARRAY_BUFFER, (GLsizeiptr)1 << 40, NULL, GL_STATIC_DRAW));
    L("BufferSubData SIZE_MAX/2", V, glBufferSubData(GL_ARRAY_BUFFER, 0, (GLsizeiptr)(SIZE_MAX / 2), fv));
    L("BufferSubData offset PTRDIFF_MAX", V, glBufferSubData(GL_ARRAY_BUFFER, PTRDIFF_MAX, 1, fv));
    L("MapBuffer after a failed BufferData", ANY, (void)glMapBuffer(GL_ARRAY_BUFFER, GL_WRITE_ONLY));
    L("UnmapBuffer", ANY, (void)glUnmapBuffer(GL_ARRAY_BUFFER));
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    L("GenLists INT_MAX", GL_OUT_OF_MEMORY, (void)glGenLists(INT_MAX));
    L("DeleteLists INT_MAX", ANY, glDeleteLists(1, INT_MAX));
    L("GenTextures INT_MAX", V, glGenTextures(INT_MAX, NULL));
    L("DeleteTextures INT_MAX", V, glDeleteTextures(INT_MAX, NULL));
    L("GenBuffers INT_MAX", V, glGenBuffers(INT_MAX, NULL));
    L("ReadPixels INT_MAX", ANY, glReadPixels(0, 0, INT_MAX, INT_MAX, GL_RGBA, GL_UNSIGNED_BYTE, NULL));
    L("DeleteLists wrapping", ANY, glDeleteLists(UINT_MAX - 2, 100));
    T("Viewport INT_MAX", glViewport(INT_MIN / 2, INT_MIN / 2, INT_MAX, INT_MAX));
    T("Scissor INT_MAX", glScissor(INT_MIN, INT_MIN, INT_MAX, INT_MAX));
    glEnable(GL_SCISSOR_TEST);
    draw_things();
    q_err("draw, huge viewport and scissor");
    glDisable(GL_SCISSOR_TEST);
    glViewport(0, 0, 256, 256);
    T("LineWidth 1e30", glLineWidth(1e30f));
    T("PointSize 1e30", glPointSize(1e30f));
    T("LineStipple INT_MAX", glLineStipple(INT_MAX, 0xaaaa));
    glEnable(GL_LINE_STIPPLE);
    draw_things();
    q_err("draw, huge line width and point size");
    glDisable(GL_LINE_STIPPLE);
    glLineWidth(1);
    glPointSize(1);
    T("PixelStorei row length INT_MAX", glPixelStorei(GL_PACK_ROW_LENGTH, INT_MAX));
    L("ReadPixels with row length INT_MAX", ANY, glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, pix));
    glPixelStorei(GL_PACK_ROW_LENGTH, 0);
    T("ListBase UINT_MAX", glListBase(UINT_MAX));
    T("CallList UINT_MAX", glCallList(UINT_MAX));
    glListBase(0);

    /* ---- NaN and infinity in every float argument ---- */
    glMatrixMode(GL_PROJECTION);
    glPushMatrix();
    glMatrixMode(GL_MODELVIEW);
    glPushMatrix();
    glPushAttrib(GL_ALL_ATTRIB_BITS);
    T("Vertex NaN", (glBegin(GL_TRIANGLES), glVertex2f(nan, 0), glVertex2f(0.5f, nan), glVertex2f(inf, -inf), glEnd()));
    T("Color NaN", glColor4fv(nanv));
    T("Normal NaN", glNormal3fv(nanv));
    T("TexCoord NaN", glTexCoord4fv(infv));
    T("SecondaryColor inf", glSecondaryColor3fv(infv));
    T("FogCoord NaN", glFogCoordf(nan));
    L("Materialf shininess NaN", ANY, glMaterialf(GL_FRONT, GL_SHININESS, nan));
    T("Materialfv diffuse NaN", glMaterialfv(GL_FRONT, GL_DIFFUSE, nanv));
    T("Lightfv position NaN", glLightfv(GL_LIGHT0, GL_POSITION, nanv));
    T("Lightfv spot direction inf", glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, infv));
    T("Lightf spot exponent inf", glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, inf));
    T("Lightf spot cutoff -inf", glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, -inf));
    T("Lightf attenuation inf", glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, inf));
    T("LightModelfv ambient inf", glLightModelfv(GL_LIGHT_MODEL_AMBIENT, infv));
    T("ClipPlane NaN", glClipPlane(GL_CLIP_PLANE0, nand));
    T("Fogfv color NaN", glFogfv(GL_FOG_COLOR, nanv));
    T("Fogf start inf", glFogf(GL_FOG_START, inf));
    T("Fogf end inf", glFogf(GL_FOG_END, inf));
    T("TexGenfv plane NaN", glTexGenfv(GL_S, GL_OBJECT_PLANE, nanv));
    T("TexEnvfv color NaN", glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, nanv));
    T("TexParameterfv border NaN", glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, nanv));
    T("TexParameterf min lod -inf", glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MIN_LOD, -inf));
    T("TexParameterf max lod inf", glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_LOD, inf));
    T("TexParameterf lod bias inf", glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_LOD_BIAS, inf));
    T("TexEnvf lod bias -inf", glTexEnvf(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, -inf));
    T("TexParameterf priority NaN", glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_PRIORITY, nan));
    T("ClearColor NaN", glClearColor(nan, inf, -inf, nan));
    T("ClearDepth inf", glClearDepth(inf));
    T("ClearAccum NaN", glClearAccum(nan, nan, nan, nan));
    T("BlendColor inf", glBlendColor(inf, -inf, nan, inf));
    T("AlphaFunc ref -inf", glAlphaFunc(GL_GREATER, -inf));
    T("PolygonOffset inf", glPolygonOffset(inf, -inf));
    T("DepthRange inf", glDepthRange(-inf, inf));
    T("PointParameterfv attenuation inf", glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, infv));
    T("PointParameterf max inf", glPointParameterf(GL_POINT_SIZE_MAX, inf));
    T("LineWidth inf", glLineWidth(inf));
    T("PointSize inf", glPointSize(inf));
    T("Rotatef NaN", glRotatef(nan, 0, 0, 1));
    T("Rotatef axis 0", glRotatef(30, 0, 0, 0));
    T("Scalef inf", glScalef(inf, 1, 1));
    T("Translatef NaN", glTranslatef(nan, 0, 0));
    T("Frustum inf", glFrustum(-inf, inf, -1, 1, 1, inf));
    T("Ortho NaN", glOrtho(nan, 1, -1, 1, -1, 1));
    T("MultMatrixf inf", glMultMatrixf(infv));
    L("RasterPos NaN", ANY, glRasterPos4f(nan, nan, nan, nan));
    T("Rectf NaN", glRectf(nan, 0, inf, 1));
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_FOG);
    glEnable(GL_CLIP_PLANE0);
    glEnable(GL_TEXTURE_GEN_S);
    glEnable(GL_TEXTURE_2D);
    glEnable(GL_NORMALIZE);
    glEnable(GL_POLYGON_OFFSET_FILL);
    glEnable(GL_BLEND);
    glEnable(GL_ALPHA_TEST);
    glEnable(GL_DEPTH_TEST);
    draw_things();
    q_err("draw with NaN state");
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    draw_things();
    glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
    draw_things();
    q_err("draw lines and points with NaN state");
    glLoadIdentity();
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glDisable(GL_CLIP_PLANE0);
    glBegin(GL_TRIANGLE_STRIP);
    glVertex4f(0, 0, 0, 0);
    glVertex4f(1, 0, 0, 0);
    glVertex4f(0, 1, nan, 1);
    glVertex4f(-inf, inf, 0, 1);
    glEnd();
    glBegin(GL_LINE_LOOP);
    glVertex4f(0, 0, 0, 0);
    glVertex4f(inf, 0, 0, 1);
    glVertex4f(0, -inf, 0, inf);
    glEnd();
    q_err("draw NaN and w = 0 vertices");
    T("Clear NaN colour", glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT));
    glPopAttrib();
    glPopMatrix();
    glMatrixMode(GL_PROJECTION);
    glPopMatrix();
    glMatrixMode(GL_MODELVIEW);
    q_err("state restored");
    T("PixelStoref alignment NaN", glPixelStoref(GL_UNPACK_ALIGNMENT, nan));
    T("PixelStoref row length inf", glPixelStoref(GL_UNPACK_ROW_LENGTH, inf));
    q_int("unpack alignment", GL_UNPACK_ALIGNMENT, 1);
    T("TexEnvf rgb scale NaN", glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, nan));
    T("SampleCoverage NaN", glSampleCoverage(nan, GL_FALSE));
    L("PixelZoom NaN", ANY, glPixelZoom(nan, inf));
    L("MapGrid1f NaN", ANY, glMapGrid1f(4, nan, inf));
    {
        /* glPolygonStipple reads the 32 x 32 bitmap the unpack state describes: with a row
         * length of 8 and alignment 1 that is 31 + 4 = 35 bytes, here the last 35 bytes before
         * a page the process may not read (a read of 128 bytes would fault) */
        long page = sysconf(_SC_PAGESIZE);
        unsigned char *two = mmap(NULL, 2 * (size_t)page, PROT_READ | PROT_WRITE,
                                  MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
        if (two == MAP_FAILED || mprotect(two + page, (size_t)page, PROT_NONE) != 0)
            tc_die("mmap of a guarded page failed");
        memset(two + page - 35, 0x5a, 35);
        glPixelStorei(GL_UNPACK_ROW_LENGTH, 8);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        T("PolygonStipple of 35 bytes before a guard page", glPolygonStipple(two + page - 35));
        glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
        munmap(two, 2 * (size_t)page);
    }

    /* the pixel, evaluator, selection, feedback and query commands (luz only: several of these
     * read far beyond the caller's arrays or allocate without bound in Mesa) */
    {
        static GLubyte px[256];
        static GLfloat fv[256];
        static GLuint names[4];
        /* the unpack state the calls above left (a row length from +inf) would make these small
         * images promise gigabytes of client memory */
        glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        L("DrawPixels INT_MAX", GL_OUT_OF_MEMORY, glDrawPixels(INT_MAX, INT_MAX, GL_RGBA, GL_UNSIGNED_BYTE, px));
        L("DrawPixels NULL", V, glDrawPixels(4, 4, GL_RGBA, GL_UNSIGNED_BYTE, NULL));
        L("CopyPixels INT_MAX", GL_OUT_OF_MEMORY, glCopyPixels(-100000, -100000, INT_MAX, INT_MAX, GL_COLOR));
        L("Bitmap INT_MAX", GL_OUT_OF_MEMORY, glBitmap(INT_MAX, INT_MAX, 0, 0, 1, 1, px));
        L("RasterPos NaN", NONE, glRasterPos4f(nan, inf, -inf, 0));
        L("WindowPos huge", NONE, glWindowPos3f(1e38f, -1e38f, nan));
        L("Bitmap NaN", NONE, glBitmap(8, 8, nan, inf, nan, -inf, px));
        L("PixelZoom huge", NONE, glPixelZoom(1e30f, -1e30f));
        L("DrawPixels zoomed", NONE, glDrawPixels(2, 2, GL_RGBA, GL_UNSIGNED_BYTE, px));
        L("PixelZoom 1", NONE, glPixelZoom(1, 1));
        L("PixelMapfv INT_MAX", V, glPixelMapfv(GL_PIXEL_MAP_I_TO_R, INT_MAX, fv));
        L("PixelMapfv NULL", V, glPixelMapfv(GL_PIXEL_MAP_I_TO_R, 4, NULL));
        L("PixelTransferf shift huge", NONE, glPixelTransferf(GL_INDEX_SHIFT, 1e30f));
        L("DrawPixels index", NONE, glDrawPixels(4, 4, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, px));
        L("PixelTransferf shift 0", NONE, glPixelTransferf(GL_INDEX_SHIFT, 0));
        L("Map1f INT_MAX", V, glMap1f(GL_MAP1_VERTEX_3, 0, 1, INT_MAX, INT_MAX, fv));
        L("Map1f NULL", V, glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 4, NULL));
        L("Map2f", NONE, glMap2f(GL_MAP2_VERTEX_3, 0, 1, 3, 4, 0, 1, 12, 4, fv));
        L("Enable MAP2", NONE, glEnable(GL_MAP2_VERTEX_3));
        L("MapGrid2f INT_MAX", NONE, glMapGrid2f(INT_MAX, 0, 1, INT_MAX, 0, 1));
        L("EvalMesh2 2^31 squared", GL_OUT_OF_MEMORY, glEvalMesh2(GL_FILL, 0, INT_MAX, 0, INT_MAX));
        L("EvalMesh2 INT_MIN..MAX", GL_OUT_OF_MEMORY, glEvalMesh2(GL_LINE, INT_MIN, INT_MAX, INT_MIN, INT_MAX));
        L("Disable MAP2", NONE, glDisable(GL_MAP2_VERTEX_3));
        L("SelectBuffer NULL", V, glSelectBuffer(4, NULL));
        L("SelectBuffer INT_MAX", NONE, glSelectBuffer(INT_MAX, names));
        L("FeedbackBuffer NULL", V, glFeedbackBuffer(4, GL_3D, NULL));
        L("FeedbackBuffer 8", NONE, glFeedbackBuffer(8, GL_3D, fv));
        L("RenderMode FEEDBACK", NONE, glRenderMode(GL_FEEDBACK));
        L("feedback overflow", NONE, draw_things());
        L("RenderMode RENDER", NONE, glRenderMode(GL_RENDER));
        L("GenQueries INT_MAX", GL_OUT_OF_MEMORY, glGenQueries(INT_MAX, names));
        L("GenQueries NULL", V, glGenQueries(2, NULL));
        L("GetQueryObjectuiv NULL", ANY, glGetQueryObjectuiv(1, GL_QUERY_RESULT, NULL));
    }

    /* the picture: cleared (NaN pictures are not specified) */
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    q_err("clear");
    q_printf("luz-only calls with an unexpected error: %d", unexpected);
    if (on_luz)
        fprintf(stderr, "errors_crash: %d luz-only calls survived, %d unexpected errors\n",
                luz_only_run, unexpected);
    return tc_end();
}
