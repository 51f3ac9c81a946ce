/* buffers.c: buffer object sizes that cannot be allocated, under an address-space limit
 * (issue 12; OpenGL 1.5 section 2.9: glBufferData with a negative size is GL_INVALID_VALUE, and
 * a store the implementation cannot make is GL_OUT_OF_MEMORY, with the buffer unchanged).
 *
 * usage: buffers LIMIT_MIB   (RLIMIT_AS in MiB before the context is made; 0: no limit)
 *
 * Prints one line per check; exit status 0 when every check holds and the process survives.
 */
#define GL_GLEXT_PROTOTYPES 1
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glext.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <sys/resource.h>
#include "robust.h"

static int failures;

static void expect(const char *what, GLenum want_a, GLenum want_b)
{
    GLenum e = glGetError();
    int ok = e == want_a || e == want_b;
    printf("%s: error 0x%04x: %s\n", what, e, ok ? "ok" : "FAIL");
    if (!ok)
        failures++;
}

int main(int argc, char **argv)
{
    long limit_mib = argc > 1 ? atol(argv[1]) : 0;
    robust_limit_address_space(limit_mib);
    static GLubyte buf[16 * 16 * 4];
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, 16, 16)) {
        fprintf(stderr, "buffers: no OSMesa context\n");
        return 1;
    }
    GLuint b;
    glGenBuffers(1, &b);
    glBindBuffer(GL_ARRAY_BUFFER, b);
    static const GLubyte small[8] = {1, 2, 3, 4, 5, 6, 7, 8};
    glBufferData(GL_ARRAY_BUFFER, sizeof small, small, GL_STATIC_DRAW);
    expect("glBufferData 8 bytes", GL_NO_ERROR, GL_NO_ERROR);

    glBufferData(GL_ARRAY_BUFFER, (GLsizeiptr)1 << 62, NULL, GL_STATIC_DRAW);
    expect("glBufferData 2^62 bytes", GL_OUT_OF_MEMORY, GL_OUT_OF_MEMORY);
    glBufferData(GL_ARRAY_BUFFER, -1, NULL, GL_STATIC_DRAW);
    expect("glBufferData -1 bytes", GL_INVALID_VALUE, GL_INVALID_VALUE);
    /* more than the address space left under a 1 GiB limit; with no limit it may succeed */
    glBufferData(GL_ARRAY_BUFFER, (GLsizeiptr)1536 << 20, NULL, GL_STATIC_DRAW);
    expect("glBufferData 1.5 GiB", GL_OUT_OF_MEMORY, limit_mib > 0 && limit_mib <= 1536 ? GL_OUT_OF_MEMORY : GL_NO_ERROR);
    if (limit_mib > 0 && limit_mib <= 1536) {
        /* the failed calls left the 8-byte store as it was */
        GLint size = 0;
        GLubyte back[8] = {0};
        glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_SIZE, &size);
        glGetBufferSubData(GL_ARRAY_BUFFER, 0, 8, back);
        int same = size == 8 && back[0] == 1 && back[7] == 8;
        printf("store unchanged after the failures: size %d: %s\n", size, same ? "ok" : "FAIL");
        if (!same)
            failures++;
    }
    glBufferSubData(GL_ARRAY_BUFFER, 0, (GLsizeiptr)1 << 62, small);
    expect("glBufferSubData 2^62 bytes", GL_INVALID_VALUE, GL_INVALID_VALUE);
    glBufferSubData(GL_ARRAY_BUFFER, 0, -1, small);
    expect("glBufferSubData -1 bytes", GL_INVALID_VALUE, GL_INVALID_VALUE);
    glDeleteBuffers(1, &b);
    OSMesaDestroyContext(ctx);
    printf("buffers limit=%ldMiB: %s\n", limit_mib, failures ? "FAIL" : "ok");
    return failures ? 1 : 0;
}
