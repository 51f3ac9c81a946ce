/* eval_surfaces: more of the evaluators. Lit bicubic patches with GL_AUTO_NORMAL through
 * glEvalMesh2 FILL, LINE and POINT; a rational GL_MAP2_VERTEX_4 patch with its automatic normal;
 * GL_MAP2_COLOR_4 and GL_MAP2_NORMAL under colour material; the highest texture-coordinate map
 * winning; a flat-shaded partial mesh over a reversed grid; a display list that keeps the control
 * points glMap2 was given; a GL_MAP1_VERTEX_4 curve with GL_MAP1_TEXTURE_COORD_1 through
 * glEvalPoint1. Queries: glGetMap{iv,fv,dv} of COEFF, ORDER, DOMAIN (integer rounding), initial
 * maps, the current values after evaluation, GL_EVAL_BIT and GL_ENABLE_BIT, and the errors of
 * section 5.1. OpenGL 1.5 section 5.1, tables 5.1 and 6.26. */
#include "common.h"

static GLfloat dome[4][4][3];

static void make_dome(float h)
{
    int i, j;
    for (i = 0; i < 4; i++)
        for (j = 0; j < 4; j++) {
            dome[i][j][0] = -0.8f + 0.53f * j;
            dome[i][j][1] = -0.8f + 0.53f * i;
            dome[i][j][2] = ((i == 1 || i == 2) && (j == 1 || j == 2)) ? h : (i + j == 3 ? 0.3f : 0.0f);
        }
}

static void lights(void)
{
    static const GLfloat pos[4] = {0.4f, 0.8f, 1.0f, 0.0f};
    static const GLfloat spec[4] = {1, 1, 1, 1};
    static const GLfloat amb[4] = {0.15f, 0.1f, 0.1f, 1};
    static const GLfloat dif[4] = {0.3f, 0.6f, 0.9f, 1};
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glEnable(GL_LIGHT0);
    tc_material(GL_FRONT_AND_BACK, amb, dif, spec, 30);
}

int main(int argc, char **argv)
{
    static const GLfloat cyl[3][2][4] = {
        /* a quarter circle in (x, z) as a rational quadratic, extruded along y; w = 1, 1/sqrt 2, 1 */
        {{-0.8f, -0.8f, 0.0f, 1.0f}, {-0.8f, 0.8f, 0.0f, 1.0f}},
        {{-0.5657f, -0.5657f, 0.5657f, 0.7071f}, {-0.5657f, 0.5657f, 0.5657f, 0.7071f}},
        {{0.0f, -0.8f, 0.8f, 1.0f}, {0.0f, 0.8f, 0.8f, 1.0f}},
    };
    static const GLfloat colors[2][2][4] = {{{1, 0, 0, 1}, {0, 1, 0, 1}}, {{0, 0, 1, 1}, {1, 1, 0, 1}}};
    static const GLfloat normals[2][2][3] = {{{-0.6f, 0, 0.8f}, {0, -0.6f, 0.8f}}, {{0.6f, 0, 0.8f}, {0, 0.6f, 0.8f}}};
    static const GLfloat tc2[2][2][2] = {{{0, 0}, {0, 0.2f}}, {{0.2f, 0}, {0.2f, 0.2f}}};
    static const GLfloat tc3[2][2][3] = {{{0, 0, 0}, {0, 3, 0}}, {{3, 0, 0}, {3, 3, 0}}};
    static const GLfloat curve4[4][4] = {{-0.8f, -0.6f, 0, 1}, {-0.2f, 0.9f, 0, 0.5f}, {0.3f, -0.9f, 0, 2}, {0.8f, 0.6f, 0, 1}};
    static const GLfloat tc1[2] = {0, 4};
    static const GLfloat quad[2][2][3] = {{{-0.8f, -0.8f, 0}, {-0.8f, 0.8f, 0}}, {{0.8f, -0.8f, 0}, {0.8f, 0.8f, 0}}};
    static const GLfloat coeff_i[3] = {1.5f, -0.5f, 2.49f};
    GLubyte tex[8 * 8 * 4];
    GLfloat got[16], dummy[64];
    GLint iv[16];
    GLdouble dv[4];
    GLuint list;
    int k;

    memset(dummy, 0, sizeof dummy);
    make_dome(1.2f);
    tc_gradient(tex, 8);
    tc_begin(argc, argv);
    tc_camera();
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, tex);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    lights();

    /* 0: lit dome, AUTO_NORMAL, FILL */
    glMap2f(GL_MAP2_VERTEX_3, 0, 1, 3, 4, 0, 1, 12, 4, &dome[0][0][0]);
    glEnable(GL_MAP2_VERTEX_3);
    glEnable(GL_AUTO_NORMAL);
    glEnable(GL_LIGHTING);
    glMapGrid2f(12, 0, 1, 12, 0, 1);
    glPushMatrix();
    tc_cell(0, 3, 3);
    glEvalMesh2(GL_FILL, 0, 12, 0, 12);
    glPopMatrix();
    /* 1: LINE */
    glPushMatrix();
    tc_cell(1, 3, 3);
    glEvalMesh2(GL_LINE, 0, 12, 0, 12);
    glPopMatrix();
    /* 2: POINT, size 3 */
    glPointSize(3);
    glPushMatrix();
    tc_cell(2, 3, 3);
    glEvalMesh2(GL_POINT, 0, 12, 0, 12);
    glPopMatrix();
    glPointSize(1);

    /* 3: rational quarter cylinder: VERTEX_4 beats VERTEX_3, its normal through w */
    glMap2f(GL_MAP2_VERTEX_4, 0, 1, 8, 3, 0, 1, 4, 2, &cyl[0][0][0]);
    glEnable(GL_MAP2_VERTEX_4);
    glMapGrid2f(16, 0, 1, 4, 0, 1);
    glPushMatrix();
    tc_cell(3, 3, 3);
    glTranslatef(0.4f, 0, 0);
    glEvalMesh2(GL_FILL, 0, 16, 0, 4);
    glPopMatrix();
    glDisable(GL_MAP2_VERTEX_4);

    /* 4: colour and normal maps under colour material, no automatic normal */
    glDisable(GL_AUTO_NORMAL);
    glMap2f(GL_MAP2_VERTEX_3, 0, 1, 6, 2, 0, 1, 3, 2, &quad[0][0][0]);
    glMap2f(GL_MAP2_COLOR_4, 0, 1, 8, 2, 0, 1, 4, 2, &colors[0][0][0]);
    glMap2f(GL_MAP2_NORMAL, 0, 1, 6, 2, 0, 1, 3, 2, &normals[0][0][0]);
    glEnable(GL_MAP2_COLOR_4);
    glEnable(GL_MAP2_NORMAL);
    glEnable(GL_COLOR_MATERIAL);
    glMapGrid2f(8, 0, 1, 8, 0, 1);
    glPushMatrix();
    tc_cell(4, 3, 3);
    glEvalMesh2(GL_FILL, 0, 8, 0, 8);
    glPopMatrix();
    /* Mesa 22 may leave a stray current colour after the first evaluated colour of a
     * primitive: set it again, while colour material still tracks it. */
    glColor4f(1, 1, 1, 1);
    glDisable(GL_COLOR_MATERIAL);
    glDisable(GL_MAP2_NORMAL);
    glDisable(GL_LIGHTING);

    /* 5: texture coordinates: TEXTURE_COORD_3 wins over _2 */
    glMap2f(GL_MAP2_TEXTURE_COORD_2, 0, 1, 4, 2, 0, 1, 2, 2, &tc2[0][0][0]);
    glMap2f(GL_MAP2_TEXTURE_COORD_3, 0, 1, 6, 2, 0, 1, 3, 2, &tc3[0][0][0]);
    glEnable(GL_MAP2_TEXTURE_COORD_2);
    glEnable(GL_MAP2_TEXTURE_COORD_3);
    glDisable(GL_MAP2_COLOR_4);
    glEnable(GL_TEXTURE_2D);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
    glPushMatrix();
    tc_cell(5, 3, 3);
    glEvalMesh2(GL_FILL, 0, 8, 0, 8);
    glPopMatrix();
    glDisable(GL_TEXTURE_2D);
    glDisable(GL_MAP2_TEXTURE_COORD_2);
    glDisable(GL_MAP2_TEXTURE_COORD_3);

    /* 6: flat shading, colour map, part of a reversed grid */
    glEnable(GL_MAP2_COLOR_4);
    glShadeModel(GL_FLAT);
    glMapGrid2f(10, 1, 0, 10, 1, 0);
    glPushMatrix();
    tc_cell(6, 3, 3);
    glEvalMesh2(GL_FILL, 2, 9, 1, 7);
    glPopMatrix();
    glShadeModel(GL_SMOOTH);
    glDisable(GL_MAP2_COLOR_4);
    glColor4f(1, 1, 1, 1);

    /* 7: a display list keeps the points glMap2 had when it was compiled */
    make_dome(1.2f);
    list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glMap2f(GL_MAP2_VERTEX_3, 0, 1, 3, 4, 0, 1, 12, 4, &dome[0][0][0]);
    glMapGrid2f(10, 0, 1, 10, 0, 1);
    glEnable(GL_AUTO_NORMAL);
    glEnable(GL_LIGHTING);
    glEvalMesh2(GL_FILL, 0, 10, 0, 10);
    glDisable(GL_LIGHTING);
    glEndList();
    make_dome(-1.5f);
    glMap2f(GL_MAP2_VERTEX_3, 0, 1, 3, 4, 0, 1, 12, 4, &dome[0][0][0]);
    glPushMatrix();
    tc_cell(7, 3, 3);
    glRotatef(-50, 1, 0, 0);
    glCallList(list);
    glPopMatrix();
    glDisable(GL_AUTO_NORMAL);

    /* 8: rational curve with a 1-D texture coordinate map, through glEvalPoint1 */
    glMap1f(GL_MAP1_VERTEX_4, 0, 1, 4, 4, &curve4[0][0]);
    glMap1f(GL_MAP1_TEXTURE_COORD_1, 0, 1, 1, 2, tc1);
    glEnable(GL_MAP1_VERTEX_4);
    glEnable(GL_MAP1_TEXTURE_COORD_1);
    glEnable(GL_TEXTURE_2D);
    glMapGrid1f(40, 0, 1);
    glLineWidth(3);
    glPushMatrix();
    tc_cell(8, 3, 3);
    glBegin(GL_LINE_STRIP);
    for (k = 0; k <= 40; k++)
        glEvalPoint1(k);
    glEnd();
    glPopMatrix();
    glLineWidth(1);
    glDisable(GL_TEXTURE_2D);
    glDisable(GL_MAP1_TEXTURE_COORD_1);

    /* ---- queries ---- */
    glGetMapfv(GL_MAP2_VERTEX_3, GL_COEFF, got);
    q_floats("map2 vertex3 coeff 0..5", got, 6);
    glGetMapiv(GL_MAP2_VERTEX_3, GL_ORDER, iv);
    q_ints("map2 vertex3 order", iv, 2);
    glGetMapfv(GL_MAP2_VERTEX_4, GL_COEFF, got);
    q_floats("map2 vertex4 coeff 4..7", got + 4, 4);
    glGetMapdv(GL_MAP2_VERTEX_4, GL_DOMAIN, dv);
    for (k = 0; k < 4; k++)
        got[k] = (GLfloat)dv[k];
    q_floats("map2 vertex4 domain (dv)", got, 4);
    glMap1f(GL_MAP1_INDEX, -0.5f, 2.5f, 1, 3, coeff_i);
    glGetMapiv(GL_MAP1_INDEX, GL_COEFF, iv);
    q_ints("map1 index coeff (iv)", iv, 3);
    glGetMapiv(GL_MAP1_INDEX, GL_DOMAIN, iv);
    q_ints("map1 index domain (iv)", iv, 2);
    glGetMapfv(GL_MAP1_COLOR_4, GL_COEFF, got);
    q_floats("initial map1 color coeff", got, 4);
    glGetMapfv(GL_MAP2_NORMAL, GL_COEFF, got);
    q_floats("map2 normal coeff 9..11", got + 9, 3);
    glGetMapiv(GL_MAP1_NORMAL, GL_ORDER, iv);
    q_ints("initial map1 normal order", iv, 1);
    glGetMapfv(GL_MAP2_TEXTURE_COORD_4, GL_DOMAIN, got);
    q_floats("initial map2 texcoord4 domain", got, 4);
    glGetMapfv(GL_MAP2_INDEX, GL_COEFF, got);
    q_floats("initial map2 index coeff", got, 1);

    /* current values are not changed by evaluation */
    glColor4f(0.2f, 0.4f, 0.6f, 1.0f);
    glNormal3f(0.0f, 1.0f, 0.0f);
    glEnable(GL_MAP1_COLOR_4);
    glEnable(GL_MAP2_COLOR_4);
    glEnable(GL_AUTO_NORMAL);
    glBegin(GL_POINTS);
    glEvalCoord1f(0.5f);
    glEvalCoord2f(0.3f, 0.6f);
    glEnd();
    q_float("current color after eval", GL_CURRENT_COLOR, 4);
    q_float("current normal after eval", GL_CURRENT_NORMAL, 3);
    glDisable(GL_MAP1_COLOR_4);
    glDisable(GL_MAP2_COLOR_4);

    /* GL_EVAL_BIT: enables, grids and AUTO_NORMAL, not the maps */
    glMapGrid1f(7, 0.25f, 0.75f);
    glPushAttrib(GL_EVAL_BIT);
    glMapGrid1f(3, -1, 1);
    glMapGrid2f(2, 0, 2, 5, 1, 3);
    glDisable(GL_AUTO_NORMAL);
    glEnable(GL_MAP1_INDEX);
    glMap1f(GL_MAP1_NORMAL, 0, 1, 3, 2, &normals[0][0][0]);
    glPopAttrib();
    q_int("eval bit: map1 grid segments", GL_MAP1_GRID_SEGMENTS, 1);
    q_float("eval bit: map1 grid domain", GL_MAP1_GRID_DOMAIN, 2);
    q_int("eval bit: map2 grid segments", GL_MAP2_GRID_SEGMENTS, 2);
    q_float("eval bit: map2 grid domain", GL_MAP2_GRID_DOMAIN, 4);
    q_enabled("eval bit: auto normal", GL_AUTO_NORMAL);
    q_enabled("eval bit: map1 index", GL_MAP1_INDEX);
    glGetMapiv(GL_MAP1_NORMAL, GL_ORDER, iv);
    q_ints("eval bit: map1 normal order kept", iv, 1);
    glPushAttrib(GL_ENABLE_BIT);
    glEnable(GL_MAP2_TEXTURE_COORD_1);
    glDisable(GL_MAP1_VERTEX_4);
    glPopAttrib();
    q_enabled("enable bit: map2 texcoord1", GL_MAP2_TEXTURE_COORD_1);
    q_enabled("enable bit: map1 vertex4", GL_MAP1_VERTEX_4);
    q_bool("glGetBooleanv map2 vertex3", GL_MAP2_VERTEX_3, 1);
    q_err("no error so far");

    /* errors */
    glMapGrid1f(0, 0, 1);
    q_err("mapgrid1 n 0");
    glMapGrid2f(1, 0, 1, -2, 0, 1);
    q_err("mapgrid2 vn -2");
    glEvalMesh1(GL_FILL, 0, 1);
    q_err("evalmesh1 fill");
    glEvalMesh2(GL_TRIANGLES, 0, 1, 0, 1);
    q_err("evalmesh2 bad mode");
    glGetMapfv(GL_TEXTURE_2D, GL_ORDER, got);
    q_err("getmap bad target");
    glGetMapfv(GL_MAP1_VERTEX_3, GL_TEXTURE_2D, got);
    q_err("getmap bad query");
    glMap1f(GL_TEXTURE_2D, 0, 1, 3, 2, dummy);
    q_err("map1 bad target");
    glMap1f(GL_MAP2_VERTEX_3, 0, 1, 3, 2, dummy);
    q_err("map1 with a map2 target");
    glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 2, NULL);
    q_err("map1 null points");
    glMap1f(GL_MAP1_VERTEX_4, 0, 1, 4, 31, dummy);
    q_err("map1 order 31");
    glMap2f(GL_MAP2_COLOR_4, 0, 1, 4, 2, 0, 1, 3, 2, dummy);
    q_err("map2 vstride 3 < 4");
    glMap2f(GL_MAP2_COLOR_4, 0, 1, 8, 2, 1, 1, 4, 2, dummy);
    q_err("map2 v1 = v2");
    glMap2f(GL_MAP2_COLOR_4, 0, 1, 8, 0, 0, 1, 4, 2, dummy);
    q_err("map2 uorder 0");
    glActiveTexture(GL_TEXTURE1);
    glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 2, dummy);
    q_err("map1 with active texture 1");
    glActiveTexture(GL_TEXTURE0);
    glBegin(GL_POINTS);
    glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 2, dummy);
    glEnd();
    q_err("map1 inside begin/end");
    glBegin(GL_POINTS);
    glMapGrid2f(2, 0, 1, 2, 0, 1);
    glEnd();
    q_err("mapgrid2 inside begin/end");
    glBegin(GL_POINTS);
    glEvalMesh2(GL_POINT, 0, 1, 0, 1);
    glEnd();
    q_err("evalmesh2 inside begin/end");
    glBegin(GL_POINTS);
    glGetMapfv(GL_MAP1_VERTEX_3, GL_ORDER, got);
    glEnd();
    q_err("getmap inside begin/end");
    glBegin(GL_POINTS);
    glEvalCoord1f(0.5f);
    glEvalPoint2(1, 1);
    glEnd();
    q_err("evalcoord and evalpoint inside begin/end");
    glGetMapiv(GL_MAP1_VERTEX_4, GL_ORDER, iv);
    q_ints("map1 vertex4 order after the errors", iv, 1);
    return tc_end();
}
