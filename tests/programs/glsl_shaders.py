"""GLSL 1.20 shaders as the GL 2.x tutorials use them, next to fixed function in one frame.

Left: a teapot with per-pixel Phong from gl_LightSource[0] and gl_FrontMaterial
(OpenGL.GL.shaders.compileProgram, used as a context manager). Middle: a torus through a
fragment-only program that posterizes fixed-function lighting's gl_Color and reads
gl_TexCoord[0] (freeglut's solids send none, so q stays 1). Right: a fixed-function lit
cube. A display list switches programs. 't' toggles the toon bands; the idle callback
advances a `time` uniform that rotates the stripe direction.
"""
import math
import sys

from OpenGL.GL import *
from OpenGL.GL.shaders import compileProgram, compileShader
from OpenGL.GLU import *
from OpenGL.GLUT import *

PHONG_VS = """#version 120
varying vec3 normal;
varying vec3 eye;
void main() {
    normal = gl_NormalMatrix * gl_Normal;
    eye = vec3(gl_ModelViewMatrix * gl_Vertex);
    gl_Position = ftransform();
}
"""
PHONG_FS = """#version 120
varying vec3 normal;
varying vec3 eye;
uniform float time;
void main() {
    vec3 n = normalize(normal);
    vec3 l = normalize(gl_LightSource[0].position.xyz - eye);
    vec3 h = normalize(l - normalize(eye));
    float d = max(dot(n, l), 0.0);
    float s = d > 0.0 ? pow(max(dot(n, h), 0.0), gl_FrontMaterial.shininess) : 0.0;
    float stripe = step(0.5, fract(4.0 * dot(eye.xy, vec2(cos(time), sin(time)))));
    vec4 base = gl_FrontLightModelProduct.sceneColor + gl_FrontLightProduct[0].ambient
              + gl_FrontLightProduct[0].diffuse * d * (0.75 + 0.25 * stripe);
    gl_FragColor = base + gl_FrontLightProduct[0].specular * s;
}
"""
TOON_FS = """
uniform float bands;
void main() {
    vec3 c = floor(gl_Color.rgb * bands + 0.5) / bands;
    gl_FragColor = vec4(c + 0.1 * gl_TexCoord[0].q, 1.0);
}
"""

state = {"time": 0.0, "bands": 3.0}
programs = {}
scene = None


def init():
    global scene
    glClearColor(0.1, 0.1, 0.15, 1.0)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT0, GL_POSITION, (2.0, 3.0, 4.0, 1.0))
    glLightfv(GL_LIGHT0, GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
    glMaterialfv(GL_FRONT, GL_DIFFUSE, (0.8, 0.5, 0.3, 1.0))
    glMaterialfv(GL_FRONT, GL_SPECULAR, (0.9, 0.9, 0.9, 1.0))
    glMaterialf(GL_FRONT, GL_SHININESS, 30.0)
    programs["phong"] = compileProgram(compileShader(PHONG_VS, GL_VERTEX_SHADER),
                                       compileShader(PHONG_FS, GL_FRAGMENT_SHADER))
    programs["toon"] = compileProgram(compileShader(TOON_FS, GL_FRAGMENT_SHADER))
    # a display list that switches programs: the torus under the toon program, then back
    scene = glGenLists(1)
    glNewList(scene, GL_COMPILE)
    glUseProgram(programs["toon"])
    glPushMatrix()
    glRotatef(60, 1, 0, 0)
    glutSolidTorus(0.25, 0.6, 24, 32)
    glPopMatrix()
    glUseProgram(0)
    glEndList()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(40.0, w / max(h, 1), 1.0, 20.0)
    glMatrixMode(GL_MODELVIEW)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glLoadIdentity()
    gluLookAt(0, 0.5, 6, 0, 0, 0, 0, 1, 0)
    phong = programs["phong"]
    with phong:
        glUniform1f(glGetUniformLocation(phong, "time"), state["time"])
        glPushMatrix()
        glTranslatef(-1.8, 0, 0)
        glutSolidTeapot(0.7)
        glPopMatrix()
    glUseProgram(programs["toon"])
    glUniform1f(glGetUniformLocation(programs["toon"], "bands"), state["bands"])
    glUseProgram(0)
    glCallList(scene)
    glPushMatrix()
    glTranslatef(1.8, 0, 0)
    glRotatef(30, 1, 1, 0)
    glutSolidCube(0.9)
    glPopMatrix()
    glutSwapBuffers()


def key(k, x, y):
    if k == b"t":
        state["bands"] = 6.0 if state["bands"] == 3.0 else 3.0
    elif k == b"\x1b":
        sys.exit(0)
    glutPostRedisplay()


def idle():
    state["time"] += 0.3
    glutPostRedisplay()


def main():
    glutInit(sys.argv)
    glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH)
    glutInitWindowSize(320, 240)
    glutCreateWindow(b"glsl shaders")
    init()
    glutReshapeFunc(reshape)
    glutDisplayFunc(display)
    glutKeyboardFunc(key)
    glutIdleFunc(idle)
    glutMainLoop()


if __name__ == "__main__":
    main()
