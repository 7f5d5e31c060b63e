"""`OpenGL.raw`: its GL, GLU and GLUT modules are glenv.gl, glenv.glu and glenv.glut (glenv.compat)."""
