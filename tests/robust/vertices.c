/* vertices.c: many vertices under an address-space limit (issue 12; OpenGL 1.5 sections 2.5,
 * 2.6, 5.4: a command that cannot get the memory it needs records GL_OUT_OF_MEMORY, and the
 * program goes on).
 *
 * usage: vertices imm|list points|tri_color|line_strip N LIMIT_MIB
 *   imm        N glVertex2f calls in one glBegin/glEnd
 *   list       the same calls compiled into a display list (GL_COMPILE), then glCallList
 *   points     GL_POINTS, one colour for all vertices
 *   tri_color  GL_TRIANGLES, a glColor3ub before every vertex (the colours vary)
 *   line_strip GL_LINE_STRIP, one colour (luz keeps such a primitive whole until glEnd)
 *   LIMIT_MIB  RLIMIT_AS in MiB before the context is made (0: no limit)
 *
 * Prints one line: what ran, the error recorded after the draw (GL_NO_ERROR or
 * GL_OUT_OF_MEMORY are the outcomes allowed), whether the draw reached the colour buffer, and
 * the peak resident set size (getrusage). Exit status 0 when the process survived with an
 * allowed error and, with GL_NO_ERROR, the vertices were drawn; 1 otherwise.
 */
#define GL_GLEXT_PROTOTYPES 1
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include "robust.h"

#define W 64
#define H 64

static void issue_vertices(GLenum mode, int tri_color, long n)
{
    glBegin(mode);
    for (long i = 0; i < n; i++) {
        /* walk the pixel centres of the window; triangles are small (2 pixels) */
        long cell = tri_color ? i / 3 : i;
        float x = (float)(cell % W) + 0.5f;
        float y = (float)((cell / W) % H) + 0.5f;
        if (tri_color) {
            int corner = (int)(i % 3);
            glColor3ub((GLubyte)(128 + (i & 127)), 255, (GLubyte)(i & 63));
            if (corner == 1)
                x += 2.0f;
            if (corner == 2)
                y += 2.0f;
        }
        glVertex2f(x, y);
    }
    glEnd();
}

static const char *error_name(GLenum e)
{
    switch (e) {
    case GL_NO_ERROR: return "GL_NO_ERROR";
    case GL_OUT_OF_MEMORY: return "GL_OUT_OF_MEMORY";
    case GL_INVALID_OPERATION: return "GL_INVALID_OPERATION";
    case GL_INVALID_VALUE: return "GL_INVALID_VALUE";
    case GL_INVALID_ENUM: return "GL_INVALID_ENUM";
    default: return "another error";
    }
}

int main(int argc, char **argv)
{
    if (argc != 5) {
        fprintf(stderr, "usage: vertices imm|list points|tri_color|line_strip N LIMIT_MIB\n");
        return 2;
    }
    int list = strcmp(argv[1], "list") == 0;
    int tri_color = strcmp(argv[2], "tri_color") == 0;
    GLenum mode = tri_color ? GL_TRIANGLES : strcmp(argv[2], "line_strip") == 0 ? GL_LINE_STRIP : GL_POINTS;
    long n = atol(argv[3]);
    long limit_mib = atol(argv[4]);
    robust_limit_address_space(limit_mib);
    static GLubyte buf[W * H * 4];
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H)) {
        fprintf(stderr, "vertices: no OSMesa context\n");
        return 1;
    }
    /* one unit per pixel (the viewport is the window's, the matrices start as identities) */
    glOrtho(0, W, 0, H, -1, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(1, 1, 1);

    GLenum compile_error = GL_NO_ERROR;
    if (list) {
        glNewList(1, GL_COMPILE);
        issue_vertices(mode, tri_color, n);
        glEndList();
        compile_error = glGetError();
        glCallList(1);
    } else {
        issue_vertices(mode, tri_color, n);
    }
    GLenum e = glGetError();
    if (e == GL_NO_ERROR)
        e = compile_error;
    glFinish();

    /* every pixel centre is covered once N reaches W*H points, 3*W*H triangle vertices, or
     * 2*W*H strip vertices (the strip walks the pixel centres twice) */
    long needed = (long)W * H * (tri_color ? 3 : mode == GL_LINE_STRIP ? 2 : 1);
    int drawn = 1;
    if (e == GL_NO_ERROR && n >= needed) {
        for (int i = 0; i < W * H; i++)
            if (buf[4 * i + 1] != 255)
                drawn = 0;
    }
    struct rusage ru;
    getrusage(RUSAGE_SELF, &ru);
    int ok = (e == GL_NO_ERROR && drawn) || e == GL_OUT_OF_MEMORY;
    printf("%s %s n=%ld limit=%ldMiB: %s%s, peak RSS %ld MiB: %s\n", argv[1], argv[2], n, limit_mib,
           error_name(e), e == GL_NO_ERROR ? (drawn ? ", drawn" : ", NOT drawn") : "",
           ru.ru_maxrss / 1024, ok ? "ok" : "FAIL");
    OSMesaDestroyContext(ctx);
    return ok ? 0 : 1;
}
