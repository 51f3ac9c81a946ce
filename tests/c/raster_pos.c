/* raster_pos: glRasterPos and glWindowPos and every CURRENT_RASTER_* value: transform through
 * modelview, projection, viewport and depth range; validity against the view volume and user
 * clip planes (an invalid position keeps its other values); unlit colours clamped; lit colours
 * (single colour, separate specular, colour material, two-sided takes the front); texture
 * coordinates of several units through texgen and the texture matrix; the distance (eye distance
 * or fog coordinate); glWindowPos's z clamp and depth range; display lists; GL_CURRENT_BIT;
 * errors between glBegin/glEnd. OpenGL 1.5 section 2.13, GL 1.4 glWindowPos, table 6.5. */
#include "common.h"

typedef void (*window_pos4f_fn)(GLfloat, GLfloat, GLfloat, GLfloat);
typedef void (*window_pos3sv_fn)(const GLshort *);

static void q_raster(const char *label)
{
    char l[200];
    GLboolean valid = 0;
    GLfloat v[4];
    glGetBooleanv(GL_CURRENT_RASTER_POSITION_VALID, &valid);
    snprintf(l, sizeof l, "%s valid", label);
    q_printf("%s: %d", l, (int)valid);
    snprintf(l, sizeof l, "%s position", label);
    q_float(l, GL_CURRENT_RASTER_POSITION, 4);
    snprintf(l, sizeof l, "%s color", label);
    q_float(l, GL_CURRENT_RASTER_COLOR, 4);
    snprintf(l, sizeof l, "%s secondary", label);
    q_float(l, GL_CURRENT_RASTER_SECONDARY_COLOR, 4);
    snprintf(l, sizeof l, "%s texcoord", label);
    q_float(l, GL_CURRENT_RASTER_TEXTURE_COORDS, 4);
    snprintf(l, sizeof l, "%s distance", label);
    glGetFloatv(GL_CURRENT_RASTER_DISTANCE, v);
    q_floats(l, v, 1);
    snprintf(l, sizeof l, "%s error", label);
    q_err(l);
}

static void q_units(const char *label, int n)
{
    char l[200];
    int u;
    for (u = 0; u < n; u++) {
        glActiveTexture(GL_TEXTURE0 + u);
        snprintf(l, sizeof l, "%s texcoord unit %d", label, u);
        q_float(l, GL_CURRENT_RASTER_TEXTURE_COORDS, 4);
    }
    glActiveTexture(GL_TEXTURE0);
}

int main(int argc, char **argv)
{
    GLint iv[4];
    GLdouble dv[4];
    GLdouble plane[4] = {1, 0, 0, -0.25};
    GLfloat fv[4] = {1, 2, 3, 4};
    GLuint list;
    tc_begin(argc, argv);
    q_raster("initial");
    q_float("initial index", GL_CURRENT_RASTER_INDEX, 1);

    /* pixel camera: the position is the pixel */
    tc_ortho_pixels();
    glRasterPos2f(10.5f, 20.25f);
    q_raster("ortho 2f");
    glRasterPos3i(100, 7, 0);
    q_int("ortho 3i position as ints", GL_CURRENT_RASTER_POSITION, 4);
    glRasterPos2sv((GLshort[2]){30, 40});
    glGetDoublev(GL_CURRENT_RASTER_POSITION, dv);
    q_printf("ortho 2sv as doubles: %g %g %g %g", dv[0], dv[1], dv[2], dv[3]);

    /* perspective, a viewport and a depth range */
    glViewport(16, 8, 200, 120);
    glDepthRange(0.25, 0.75);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1, 1, -1, 1, 2, 20);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0, 0, -6);
    glRasterPos3f(0.5f, -0.25f, 1);
    q_raster("frustum 3f");
    glRasterPos4f(1, 0.5f, 0, 2);
    q_raster("frustum 4f w=2");
    glRasterPos4dv((GLdouble[4]){0.25, 0.25, -1, 0.5});
    q_raster("frustum 4dv w=0.5");

    /* outside the view volume: invalid, the rest stays */
    glColor3f(0, 1, 0);
    glRasterPos3f(5, 0, 0);
    q_raster("outside right");
    glRasterPos3f(0, 0, 10);
    q_raster("behind the eye");
    glRasterPos3f(0, 0, -30);
    q_raster("beyond far");
    glRasterPos3f(0, 0, 0);
    q_raster("back inside");

    /* a user clip plane x >= 0.25 */
    glClipPlane(GL_CLIP_PLANE3, plane);
    glEnable(GL_CLIP_PLANE3);
    glRasterPos2f(0, 0);
    q_raster("clipped by plane 3");
    glRasterPos2f(0.5f, 0);
    q_raster("inside plane 3");
    glDisable(GL_CLIP_PLANE3);

    /* unlit colours are the current ones (Mesa does not clamp them here, the spec does: only
     * colours in [0, 1] are compared); the index stays (RGBA mode) */
    glColor4f(1, 0, 0.5f, 0.25f);
    glSecondaryColor3f(0.5f, 1, 0.75f);
    glIndexf(7);
    glRasterPos2f(0, 0);
    q_raster("unlit");
    q_float("unlit index", GL_CURRENT_RASTER_INDEX, 1);
    glGetIntegerv(GL_CURRENT_RASTER_COLOR, iv);
    q_ints("unlit color as ints", iv, 4);

    /* lighting: a positional light, a directional one, specular. Mesa lights the raster position
     * with the object-space point, so the modelview is the identity here (the camera's
     * translation moves into the projection) */
    glMatrixMode(GL_PROJECTION);
    glTranslatef(0, 0, -6);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    glLightfv(GL_LIGHT0, GL_POSITION, (GLfloat[4]){1, 2, 3, 1});
    glLightfv(GL_LIGHT0, GL_DIFFUSE, (GLfloat[4]){0.8f, 0.6f, 0.4f, 1});
    glLightfv(GL_LIGHT0, GL_SPECULAR, (GLfloat[4]){0.5f, 0.5f, 0.5f, 1});
    glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.1f);
    glLightfv(GL_LIGHT1, GL_POSITION, (GLfloat[4]){-1, 0, 1, 0});
    glLightfv(GL_LIGHT1, GL_DIFFUSE, (GLfloat[4]){0.1f, 0.3f, 0.5f, 1});
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, (GLfloat[4]){0.7f, 0.7f, 0.7f, 1});
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 20);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, (GLfloat[4]){0.9f, 0.8f, 0.7f, 0.6f});
    glNormal3f(0, 0.6f, 0.8f);
    glRasterPos3f(0.2f, -0.1f, 0.5f);
    q_raster("lit");
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
    glRasterPos3f(0.2f, -0.1f, 0.5f);
    q_raster("lit separate specular");
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1);
    glMaterialfv(GL_BACK, GL_DIFFUSE, (GLfloat[4]){0, 0, 1, 1});
    glNormal3f(0, 0, -1);
    glRasterPos3f(0.2f, -0.1f, 0.5f);
    q_raster("lit two-sided, normal away");
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 0);
    glNormal3f(0, 0.6f, 0.8f);
    glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
    glColor4f(0.2f, 0.9f, 0.4f, 0.5f);
    glRasterPos3f(-0.3f, 0.3f, 0);
    q_raster("lit colour material");
    glDisable(GL_COLOR_MATERIAL);
    glDisable(GL_LIGHTING);
    glMatrixMode(GL_PROJECTION);
    glTranslatef(0, 0, 6);
    glMatrixMode(GL_MODELVIEW);
    glTranslatef(0, 0, -6);

    /* texture coordinates: current, texgen, texture matrix, on several units */
    glColor4f(1, 1, 1, 1);
    glTexCoord4f(0.1f, 0.2f, 0.3f, 1);
    glMultiTexCoord4f(GL_TEXTURE1, 0.5f, 0.25f, 0.125f, 2);
    glMultiTexCoord2f(GL_TEXTURE2, 3, 4);
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
    glTexGenfv(GL_S, GL_OBJECT_PLANE, (GLfloat[4]){2, 0, 1, 0.5f});
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
    glTexGenfv(GL_T, GL_EYE_PLANE, (GLfloat[4]){0, 1, 0.5f, 0});
    glEnable(GL_TEXTURE_GEN_S);
    glEnable(GL_TEXTURE_GEN_T);
    glActiveTexture(GL_TEXTURE1);
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glTranslatef(1, 2, 3);
    glScalef(2, 2, 2);
    glMatrixMode(GL_MODELVIEW);
    glActiveTexture(GL_TEXTURE2);
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
    glEnable(GL_TEXTURE_GEN_S);
    glEnable(GL_TEXTURE_GEN_T);
    glActiveTexture(GL_TEXTURE0);
    glNormal3f(0, 0.6f, 0.8f);
    glRasterPos3f(0.4f, 0.2f, -0.5f);
    q_raster("texgen");
    q_units("texgen", 4);
    glWindowPos2i(5, 6);
    q_units("window pos", 4);
    glActiveTexture(GL_TEXTURE2);
    glDisable(GL_TEXTURE_GEN_S);
    glDisable(GL_TEXTURE_GEN_T);
    glActiveTexture(GL_TEXTURE0);
    glDisable(GL_TEXTURE_GEN_S);
    glDisable(GL_TEXTURE_GEN_T);

    /* a rotated modelview: eye-linear planes, reflection and normal maps. Mesa takes the
     * eye-space normal only on units that texture (else the object-space one), so units 1
     * and 3 get a complete 1x1 texture */
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, 1);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, (GLubyte[4]){255, 255, 255, 255});
    glEnable(GL_TEXTURE_2D);
    glActiveTexture(GL_TEXTURE3);
    glBindTexture(GL_TEXTURE_2D, 1);
    glEnable(GL_TEXTURE_2D);
    glActiveTexture(GL_TEXTURE0);
    glPushMatrix();
    glRotatef(30, 1, 1, 0);
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
    glTexGenfv(GL_S, GL_EYE_PLANE, (GLfloat[4]){1, 0.5f, 0, 0.25f});
    glEnable(GL_TEXTURE_GEN_S);
    glEnable(GL_TEXTURE_GEN_T);
    glActiveTexture(GL_TEXTURE1);
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_NORMAL_MAP);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_NORMAL_MAP);
    glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, GL_NORMAL_MAP);
    glEnable(GL_TEXTURE_GEN_S);
    glEnable(GL_TEXTURE_GEN_T);
    glEnable(GL_TEXTURE_GEN_R);
    glActiveTexture(GL_TEXTURE3);
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP);
    glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP);
    glEnable(GL_TEXTURE_GEN_S);
    glEnable(GL_TEXTURE_GEN_T);
    glEnable(GL_TEXTURE_GEN_R);
    glActiveTexture(GL_TEXTURE0);
    glNormal3f(0.48f, 0.6f, 0.64f);
    glRasterPos3f(-0.6f, 0.3f, 0.2f);
    q_raster("rotated texgen");
    q_units("rotated texgen", 4);
    glDisable(GL_TEXTURE_GEN_S);
    glDisable(GL_TEXTURE_GEN_T);
    glActiveTexture(GL_TEXTURE1);
    glDisable(GL_TEXTURE_GEN_S);
    glDisable(GL_TEXTURE_GEN_T);
    glDisable(GL_TEXTURE_GEN_R);
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glDisable(GL_TEXTURE_2D);
    glActiveTexture(GL_TEXTURE3);
    glDisable(GL_TEXTURE_GEN_S);
    glDisable(GL_TEXTURE_GEN_T);
    glDisable(GL_TEXTURE_GEN_R);
    glDisable(GL_TEXTURE_2D);
    glActiveTexture(GL_TEXTURE0);
    glPopMatrix();

    /* the distance: the fog coordinate when that is the source */
    glFogCoordf(3.5f);
    glFogi(GL_FOG_COORDINATE_SOURCE, GL_FOG_COORDINATE);
    glRasterPos3f(0.5f, 0.5f, 0.5f);
    q_raster("fog coordinate source");
    glWindowPos3f(1, 2, 0.5f);
    q_raster("window pos fog coordinate source");
    glFogi(GL_FOG_COORDINATE_SOURCE, GL_FRAGMENT_DEPTH);

    /* glWindowPos: direct, always valid, z clamped then through the depth range */
    glColor4f(1.5f, 0.5f, -0.5f, 1);
    glSecondaryColor3f(0.25f, 0.5f, 2);
    glEnable(GL_LIGHTING);
    glRasterPos3f(5, 0, 0);
    q_raster("invalid before window pos");
    glWindowPos3f(-20.5f, 500.25f, 0.5f);
    q_raster("window pos 3f");
    glWindowPos3d(1, 2, 2);
    q_raster("window pos z above 1");
    glWindowPos3iv((GLint[3]){3, 4, -1});
    q_raster("window pos 3iv z below 0");
    glWindowPos2fARB(7, 8);
    q_raster("window pos 2f ARB");
    ((window_pos4f_fn)OSMesaGetProcAddress("glWindowPos4fMESA"))(1, 2, 0.25f, 3);
    q_raster("window pos 4f MESA");
    ((window_pos3sv_fn)OSMesaGetProcAddress("glWindowPos3svMESA"))((GLshort[3]){9, 10, 1});
    q_raster("window pos 3sv MESA");
    glDisable(GL_LIGHTING);
    glColor4f(1, 1, 1, 1);
    glSecondaryColor3f(0, 0, 0);

    /* display lists compile both */
    list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glRasterPos2f(0.25f, 0.5f);
    glWindowPos2f(33, 44);
    glRasterPos2fv(fv);
    glEndList();
    q_raster("after compiling");
    glNewList(list + 0, GL_COMPILE);
    glRasterPos2f(0.25f, 0.5f);
    glEndList();
    glCallList(list);
    q_raster("after calling");

    /* GL_CURRENT_BIT saves the raster position */
    glWindowPos2f(3, 4);
    glPushAttrib(GL_CURRENT_BIT);
    glRasterPos3f(9, 0, 0);
    q_raster("pushed, invalid");
    glPopAttrib();
    q_raster("popped");
    glPushAttrib(GL_LIGHTING_BIT);
    glWindowPos2f(11, 12);
    glPopAttrib();
    q_raster("lighting bit does not restore it");

    /* errors */
    glBegin(GL_POINTS);
    glRasterPos2f(0, 0);
    glWindowPos2f(50, 50);
    glEnd();
    q_err("raster pos between begin and end");
    q_raster("unchanged after the refused commands");

    tc_end();
    return 0;
}
