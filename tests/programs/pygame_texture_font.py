"""pygame + OpenGL: a texture painted with pygame.draw on a Surface and a pygame.font text
texture (pygame.image.tostring), turned by the arrow keys, a marker where the mouse clicks,
animated with pygame.time; runs until QUIT."""
import pygame
from pygame.locals import *
from OpenGL.GL import *


def surface_texture(surface):
    data = pygame.image.tostring(surface, "RGBA", True)
    name = glGenTextures(1)
    glBindTexture(GL_TEXTURE_2D, name)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST)
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, surface.get_width(), surface.get_height(), 0,
                 GL_RGBA, GL_UNSIGNED_BYTE, data)
    return name, surface.get_size()


def quad(x0, y0, x1, y1):
    glBegin(GL_QUADS)
    glTexCoord2f(0, 0); glVertex2f(x0, y0)
    glTexCoord2f(1, 0); glVertex2f(x1, y0)
    glTexCoord2f(1, 1); glVertex2f(x1, y1)
    glTexCoord2f(0, 1); glVertex2f(x0, y1)
    glEnd()


def main():
    pygame.init()
    pygame.display.gl_set_attribute(GL_DEPTH_SIZE, 24)
    screen = pygame.display.set_mode((160, 120), OPENGL | DOUBLEBUF)
    pygame.display.set_caption("texture and font")
    width, height = screen.get_size()
    assert pygame.display.get_surface().get_size() == (width, height)

    paint = pygame.Surface((32, 32), SRCALPHA)
    paint.fill((40, 90, 200, 255))
    pygame.draw.circle(paint, (250, 220, 40), (16, 16), 11)
    pygame.draw.line(paint, (255, 255, 255), (0, 31), (31, 0), 3)
    pygame.draw.rect(paint, (200, 30, 30), (2, 2, 8, 8))
    checker, _ = surface_texture(paint)

    font = pygame.font.Font(None, 28)
    text, (tw, th) = surface_texture(font.render("glenv!", True, (255, 255, 255)))

    glViewport(0, 0, width, height)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(0, width, height, 0, -1, 1)   # pygame's pixels: y down
    glMatrixMode(GL_MODELVIEW)
    glEnable(GL_TEXTURE_2D)
    glEnable(GL_BLEND)
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA)

    clock = pygame.time.Clock()
    angle, marks, running = 0.0, [], True
    while running:
        for event in pygame.event.get():
            if event.type == QUIT:
                running = False
            elif event.type == KEYDOWN and event.key == K_LEFT:
                angle -= 45.0
            elif event.type == KEYDOWN and event.key == K_ESCAPE:
                running = False
            elif event.type == MOUSEBUTTONDOWN and event.button == 1:
                marks.append(event.pos)
        held = pygame.key.get_pressed()
        if held[K_RIGHT]:
            angle += 20.0
        t = pygame.time.get_ticks() / 1000.0
        glClearColor(0.15, 0.15, 0.2, 1)
        glClear(GL_COLOR_BUFFER_BIT)
        glLoadIdentity()
        glTranslatef(55, 60, 0)
        glRotatef(angle + 60.0 * t, 0, 0, 1)
        glBindTexture(GL_TEXTURE_2D, checker)
        glColor4f(1, 1, 1, 1)
        quad(-32, 32, 32, -32)   # the Surface's top row at the top
        glLoadIdentity()
        glBindTexture(GL_TEXTURE_2D, text)
        quad(95, 20 + th, 95 + tw, 20)
        glDisable(GL_TEXTURE_2D)
        glColor4f(0.2, 1.0, 0.4, 0.8)
        for x, y in marks:
            glBegin(GL_QUADS)
            glVertex2f(x - 4, y - 4); glVertex2f(x + 4, y - 4); glVertex2f(x + 4, y + 4); glVertex2f(x - 4, y + 4)
            glEnd()
        # a stencil mask: this window asked for no stencil buffer, so the test passes everything
        # (GL: no stencil buffer, no stencil test) and both bars show whole
        glEnable(GL_STENCIL_TEST)
        glClear(GL_STENCIL_BUFFER_BIT)
        glStencilFunc(GL_NEVER, 1, 1)
        glStencilOp(GL_REPLACE, GL_REPLACE, GL_REPLACE)
        glColor4f(0.9, 0.4, 0.9, 1.0)
        glRectf(100, 70, 120, 110)
        glStencilFunc(GL_EQUAL, 1, 1)
        glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP)
        glColor4f(0.4, 0.9, 0.9, 1.0)
        glRectf(95, 100, 155, 115)
        glDisable(GL_STENCIL_TEST)
        glEnable(GL_TEXTURE_2D)
        pygame.display.flip()
        clock.tick(60)
    pygame.quit()


main()
