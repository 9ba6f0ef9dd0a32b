/* Linked with -lGL -lGLU -lglut: a freeglut window whose first display clears green, draws a GLU disk
 * in red at the centre and reads both back. Prints the renderer and the pixels; exit 0 when right. */
#include <GL/freeglut.h>
#include <GL/glu.h>
#include <stdio.h>
#include <stdlib.h>

static void display_once(void) {
    unsigned char corner[4] = {0}, centre[4] = {0};
    GLUquadric* quadric = gluNewQuadric();
    glClearColor(0.0f, 1.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    gluOrtho2D(-1.0, 1.0, -1.0, 1.0);
    glColor3f(1.0f, 0.0f, 0.0f);
    gluDisk(quadric, 0.0, 0.5, 16, 1);
    gluDeleteQuadric(quadric);
    glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, corner);
    glReadPixels(16, 16, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, centre);
    printf("renderer: %s\ncorner: %u %u %u\ncentre: %u %u %u\n", (const char*)glGetString(GL_RENDERER),
           corner[0], corner[1], corner[2], centre[0], centre[1], centre[2]);
    exit(corner[1] == 255 && corner[0] == 0 && centre[0] == 255 && centre[1] == 0 ? 0 : 1);
}

int main(int argc, char** argv) {
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_RGBA | GLUT_SINGLE);
    glutInitWindowSize(32, 32);
    glutCreateWindow("swgl link test");
    glutDisplayFunc(display_once);
    glutMainLoop();
    return 2;
}
