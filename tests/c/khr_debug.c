/* khr_debug: debug output (GL_KHR_debug, sections 5.5 and 6.1.15 of the extension) in a
 * compatibility context: DEBUG_OUTPUT starts disabled and then nothing is made; once enabled, each
 * GL error reaches the callback (source API, type ERROR, severity HIGH) with the user parameter,
 * and without a callback goes to the message log; glDebugMessageControl by type, by severity and
 * by id; the default LOW filter; glDebugMessageInsert and its errors; debug groups (push and pop
 * messages, inherited and restored controls, underflow); the pointer queries; object labels of
 * buffers, textures, queries and display lists, and their errors. Message ids of GL errors and
 * message texts are implementation-dependent and not printed; the program's own are.
 * The picture is a plain clear.
 */
#include "common.h"

static int calls;
static GLenum last_source, last_type, last_severity;
static GLuint last_id;
static const void *last_user;
static char last_text[256];

static void GLAPIENTRY on_message(GLenum source, GLenum type, GLuint id, GLenum severity, GLsizei length,
                                  const GLchar *message, const void *user)
{
    calls++;
    last_source = source;
    last_type = type;
    last_severity = severity;
    last_id = id;
    last_user = user;
    snprintf(last_text, sizeof last_text, "%.*s", (int)length, message);
}

static void q_last(const char *label, int with_text)
{
    q_printf("%s: calls %d source 0x%x type 0x%x severity 0x%x user %s", label, calls, last_source,
             last_type, last_severity, last_user == (const void *)&calls ? "ours" : "other");
    if (with_text)
        q_printf("%s: id %u text '%s'", label, last_id, last_text);
}

int main(int argc, char **argv)
{
    static const int user_tag = 0;
    GLint v = -1;
    (void)user_tag;
    tc_begin(argc, argv);
    q_enabled("debug output at start", GL_DEBUG_OUTPUT);
    q_enabled("synchronous at start", GL_DEBUG_OUTPUT_SYNCHRONOUS);
    glGetIntegerv(GL_MAX_DEBUG_MESSAGE_LENGTH, &v);
    q_printf("max message length >= 1: %d", v >= 1);
    glGetIntegerv(GL_MAX_DEBUG_GROUP_STACK_DEPTH, &v);
    q_printf("max group depth >= 64: %d", v >= 64);
    glGetIntegerv(GL_MAX_LABEL_LENGTH, &v);
    q_printf("max label length >= 256: %d", v >= 256);
    q_int("group depth", GL_DEBUG_GROUP_STACK_DEPTH, 1);

    /* The log, with debug output enabled and no callback. */
    glEnable(GL_DEBUG_OUTPUT);
    glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
    q_err("enable");
    glEnable(0x1234);
    glGetError();
    q_int("logged after one error", GL_DEBUG_LOGGED_MESSAGES, 1);
    {
        GLenum src = 0, type = 0, sev = 0;
        GLuint id = 0;
        GLsizei len = 0;
        GLchar text[4096];
        GLuint n = glGetDebugMessageLog(4, sizeof text, &src, &type, &id, &sev, &len, text);
        q_printf("log: %u message, source 0x%x type 0x%x severity 0x%x, length matches %d", n, src, type,
                 sev, len == (GLsizei)strlen(text) + 1);
    }
    q_int("logged after reading", GL_DEBUG_LOGGED_MESSAGES, 1);
    glDebugMessageInsert(GL_DEBUG_SOURCE_APPLICATION, GL_DEBUG_TYPE_MARKER, 77, GL_DEBUG_SEVERITY_NOTIFICATION, -1,
                         "frame start");
    q_int("next logged length", GL_DEBUG_NEXT_LOGGED_MESSAGE_LENGTH, 1);
    {
        GLchar small[4];
        GLuint n = glGetDebugMessageLog(1, sizeof small, NULL, NULL, NULL, NULL, NULL, small);
        q_printf("a log buffer too small takes nothing: %u", n);
        glGetDebugMessageLog(1, -1, NULL, NULL, NULL, NULL, NULL, small);
        q_err("negative log buffer size");
        GLuint id = 0;
        GLchar text[64] = "";
        n = glGetDebugMessageLog(1, sizeof text, NULL, NULL, &id, NULL, NULL, text);
        q_printf("inserted: %u id %u text '%s'", n, id, text);
    }

    /* The callback. */
    glDebugMessageCallback(on_message, &calls);
    {
        void *p = NULL;
        glGetPointerv(GL_DEBUG_CALLBACK_FUNCTION, &p);
        q_printf("callback pointer is ours: %d", p == (void *)on_message);
        glGetPointerv(GL_DEBUG_CALLBACK_USER_PARAM, &p);
        q_printf("user pointer is ours: %d", p == (void *)&calls);
    }
    glTexParameteri(GL_TEXTURE_2D, 0x1234, 0);
    q_last("bad texparameter", 0);
    q_err("its error");
    glLineWidth(-1.0f);
    q_last("negative line width", 0);
    glGetError();
    q_int("nothing logged with a callback", GL_DEBUG_LOGGED_MESSAGES, 1);

    /* Control: errors off, then on again; LOW starts disabled. */
    glDebugMessageControl(GL_DONT_CARE, GL_DEBUG_TYPE_ERROR, GL_DONT_CARE, 0, NULL, GL_FALSE);
    glEnable(0x1234);
    glGetError();
    q_last("errors disabled", 0);
    glDebugMessageControl(GL_DONT_CARE, GL_DEBUG_TYPE_ERROR, GL_DONT_CARE, 0, NULL, GL_TRUE);
    glDebugMessageInsert(GL_DEBUG_SOURCE_THIRD_PARTY, GL_DEBUG_TYPE_OTHER, 5, GL_DEBUG_SEVERITY_LOW, 5, "low!!");
    q_last("a LOW message is off at first", 0);
    glDebugMessageControl(GL_DONT_CARE, GL_DONT_CARE, GL_DEBUG_SEVERITY_LOW, 0, NULL, GL_TRUE);
    glDebugMessageInsert(GL_DEBUG_SOURCE_THIRD_PARTY, GL_DEBUG_TYPE_OTHER, 5, GL_DEBUG_SEVERITY_LOW, 3, "low!!");
    q_last("LOW enabled", 1);
    {
        GLuint ids[2] = {8, 9};
        glDebugMessageControl(GL_DEBUG_SOURCE_APPLICATION, GL_DEBUG_TYPE_MARKER, GL_DONT_CARE, 2, ids, GL_FALSE);
        glDebugMessageInsert(GL_DEBUG_SOURCE_APPLICATION, GL_DEBUG_TYPE_MARKER, 9, GL_DEBUG_SEVERITY_HIGH, -1, "nine");
        q_last("id 9 disabled", 1);
        glDebugMessageInsert(GL_DEBUG_SOURCE_APPLICATION, GL_DEBUG_TYPE_MARKER, 10, GL_DEBUG_SEVERITY_HIGH, -1, "ten");
        q_last("id 10 still on", 1);
        glDebugMessageControl(GL_DONT_CARE, GL_DEBUG_TYPE_MARKER, GL_DONT_CARE, 2, ids, GL_FALSE);
        q_err("ids with a DONT_CARE source");
        glDebugMessageControl(GL_DEBUG_SOURCE_APPLICATION, GL_DEBUG_TYPE_MARKER, GL_DEBUG_SEVERITY_HIGH, 2, ids, GL_FALSE);
        q_err("ids with a severity");
        glDebugMessageControl(0x1234, GL_DONT_CARE, GL_DONT_CARE, 0, NULL, GL_FALSE);
        q_err("bad source");
        glDebugMessageControl(GL_DONT_CARE, GL_DONT_CARE, GL_DONT_CARE, -1, NULL, GL_FALSE);
        q_err("negative count");
    }
    calls = 0;
    glDebugMessageInsert(GL_DEBUG_SOURCE_API, GL_DEBUG_TYPE_MARKER, 1, GL_DEBUG_SEVERITY_HIGH, -1, "api");
    q_err("insert from the API source");
    glDebugMessageInsert(GL_DEBUG_SOURCE_APPLICATION, GL_DEBUG_TYPE_MARKER, 1, 0x1234, -1, "x");
    q_err("insert with a bad severity");
    q_printf("error messages seen for those: %d", calls);

    /* Groups. */
    calls = 0;
    glPushDebugGroup(GL_DEBUG_SOURCE_APPLICATION, 42, -1, "shadow pass");
    q_last("push", 1);
    q_int("group depth pushed", GL_DEBUG_GROUP_STACK_DEPTH, 1);
    glDebugMessageControl(GL_DONT_CARE, GL_DEBUG_TYPE_ERROR, GL_DONT_CARE, 0, NULL, GL_FALSE);
    glEnable(0x1234);
    glGetError();
    q_last("error off inside the group", 0);
    glPopDebugGroup();
    q_last("pop", 1);
    glEnable(0x1234);
    glGetError();
    q_last("error on again after the pop", 0);
    glPopDebugGroup();
    q_err("pop of the default group");
    glPushDebugGroup(GL_DEBUG_SOURCE_API, 1, -1, "x");
    q_err("push from the API source");

    /* Labels. */
    {
        GLuint buf, tex, query, list;
        GLchar out[64];
        GLsizei len = -1;
        glGenBuffers(1, &buf);
        glBindBuffer(GL_ARRAY_BUFFER, buf);
        glGenTextures(1, &tex);
        glBindTexture(GL_TEXTURE_2D, tex);
        glGenQueries(1, &query);
        list = glGenLists(1);
        glNewList(list, GL_COMPILE);
        glEndList();
        glObjectLabel(GL_BUFFER, buf, -1, "vertices");
        glObjectLabel(GL_TEXTURE, tex, 4, "woodgrain");
        glObjectLabel(GL_QUERY, query, -1, "occlusion");
        glObjectLabel(GL_DISPLAY_LIST, list, -1, "scene");
        q_err("labels");
        glGetObjectLabel(GL_BUFFER, buf, sizeof out, &len, out);
        q_printf("buffer label '%s' %d", out, len);
        glGetObjectLabel(GL_TEXTURE, tex, sizeof out, &len, out);
        q_printf("texture label '%s' %d", out, len);
        glGetObjectLabel(GL_QUERY, query, 5, &len, out);
        q_printf("query label cut '%s' %d", out, len);
        glGetObjectLabel(GL_DISPLAY_LIST, list, sizeof out, &len, out);
        q_printf("list label '%s' %d", out, len);
        glGetObjectLabel(GL_DISPLAY_LIST, list, 0, &len, NULL);
        q_printf("list label length %d", len);
        glObjectLabel(GL_BUFFER, buf, 0, NULL);
        glGetObjectLabel(GL_BUFFER, buf, sizeof out, &len, out);
        q_printf("buffer label removed '%s' %d", out, len);
        glObjectLabel(GL_TEXTURE, 999, -1, "x");
        q_err("label of no texture");
        glObjectLabel(0x1234, tex, -1, "x");
        q_err("bad identifier");
        glGetObjectLabel(GL_TEXTURE, tex, -1, &len, out);
        q_err("negative label buffer size");
    }
    glDebugMessageCallback(NULL, NULL);
    {
        void *p = &calls;
        glGetPointerv(GL_DEBUG_CALLBACK_FUNCTION, &p);
        q_printf("callback cleared: %d", p == NULL);
    }
    glDisable(GL_DEBUG_OUTPUT);
    glEnable(0x1234);
    glGetError();
    q_int("nothing logged when disabled", GL_DEBUG_LOGGED_MESSAGES, 1);
    glClearColor(0.2f, 0.4f, 0.6f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    return tc_end();
}
