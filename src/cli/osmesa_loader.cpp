// The OpenGL and OSMesa entry points that src/render/osmesa_backend.cpp calls, resolved from
// libOSMesa when a picture is first drawn instead of when the program starts.
//
// Why: libOSMesa brings libLLVM, and mapping and relocating it cost most of the process time of
// an easy `tvplan plan --no-render` (issue 21 item 2), which draws nothing. The tvplan
// executable links this file instead of -lOSMesa (CMakeLists.txt); the test executable links
// libOSMesa itself. The prototypes come from <GL/osmesa.h> (which includes <GL/gl.h>) in an
// extern "C" scope, so a forwarder whose signature disagrees with the header does not compile.
#include <GL/osmesa.h>

#include "cli/lazy_library.h"

TVPLAN_LAZY_LIBRARY(osmesa_symbol, "libOSMesa", "the pictures", "libOSMesa.so.8", "libOSMesa.so")

#define TVPLAN_OSMESA_FORWARD(ret, name, params, args) \
  TVPLAN_LAZY_FORWARD(osmesa_symbol, ret, GLAPIENTRY, name, params, args)

extern "C" {
TVPLAN_OSMESA_FORWARD(OSMesaContext, OSMesaCreateContextExt, (GLenum format, GLint depthBits, GLint stencilBits, GLint accumBits, OSMesaContext sharelist), (format, depthBits, stencilBits, accumBits, sharelist))
TVPLAN_OSMESA_FORWARD(void, OSMesaDestroyContext, (OSMesaContext ctx), (ctx))
TVPLAN_OSMESA_FORWARD(void, OSMesaGetIntegerv, (GLint pname, GLint *value), (pname, value))
TVPLAN_OSMESA_FORWARD(GLboolean, OSMesaMakeCurrent, (OSMesaContext ctx, void *buffer, GLenum type, GLsizei width, GLsizei height), (ctx, buffer, type, width, height))
TVPLAN_OSMESA_FORWARD(void, glBegin, (GLenum mode), (mode))
TVPLAN_OSMESA_FORWARD(void, glBlendFunc, (GLenum sfactor, GLenum dfactor), (sfactor, dfactor))
TVPLAN_OSMESA_FORWARD(void, glClear, (GLbitfield mask), (mask))
TVPLAN_OSMESA_FORWARD(void, glClearColor, (GLclampf red, GLclampf green, GLclampf blue, GLclampf alpha), (red, green, blue, alpha))
TVPLAN_OSMESA_FORWARD(void, glClearDepth, (GLclampd depth), (depth))
TVPLAN_OSMESA_FORWARD(void, glColor3f, (GLfloat red, GLfloat green, GLfloat blue), (red, green, blue))
TVPLAN_OSMESA_FORWARD(void, glColor4f, (GLfloat red, GLfloat green, GLfloat blue, GLfloat alpha), (red, green, blue, alpha))
TVPLAN_OSMESA_FORWARD(void, glColorMaterial, (GLenum face, GLenum mode), (face, mode))
TVPLAN_OSMESA_FORWARD(void, glCullFace, (GLenum mode), (mode))
TVPLAN_OSMESA_FORWARD(void, glDepthFunc, (GLenum func), (func))
TVPLAN_OSMESA_FORWARD(void, glDepthMask, (GLboolean flag), (flag))
TVPLAN_OSMESA_FORWARD(void, glDisable, (GLenum cap), (cap))
TVPLAN_OSMESA_FORWARD(void, glDisableClientState, (GLenum cap), (cap))
TVPLAN_OSMESA_FORWARD(void, glDrawArrays, (GLenum mode, GLint first, GLsizei count), (mode, first, count))
TVPLAN_OSMESA_FORWARD(void, glEnable, (GLenum cap), (cap))
TVPLAN_OSMESA_FORWARD(void, glEnableClientState, (GLenum cap), (cap))
TVPLAN_OSMESA_FORWARD(void, glEnd, (void), ())
TVPLAN_OSMESA_FORWARD(void, glFinish, (void), ())
TVPLAN_OSMESA_FORWARD(void, glLightModelfv, (GLenum pname, const GLfloat *params), (pname, params))
TVPLAN_OSMESA_FORWARD(void, glLightModeli, (GLenum pname, GLint param), (pname, param))
TVPLAN_OSMESA_FORWARD(void, glLightfv, (GLenum light, GLenum pname, const GLfloat *params), (light, pname, params))
TVPLAN_OSMESA_FORWARD(void, glLineWidth, (GLfloat width), (width))
TVPLAN_OSMESA_FORWARD(void, glLoadIdentity, (void), ())
TVPLAN_OSMESA_FORWARD(void, glLoadMatrixd, (const GLdouble *m), (m))
TVPLAN_OSMESA_FORWARD(void, glMaterialf, (GLenum face, GLenum pname, GLfloat param), (face, pname, param))
TVPLAN_OSMESA_FORWARD(void, glMaterialfv, (GLenum face, GLenum pname, const GLfloat *params), (face, pname, params))
TVPLAN_OSMESA_FORWARD(void, glMatrixMode, (GLenum mode), (mode))
TVPLAN_OSMESA_FORWARD(void, glMultMatrixd, (const GLdouble *m), (m))
TVPLAN_OSMESA_FORWARD(void, glNormalPointer, (GLenum type, GLsizei stride, const GLvoid *ptr), (type, stride, ptr))
TVPLAN_OSMESA_FORWARD(void, glPolygonOffset, (GLfloat factor, GLfloat units), (factor, units))
TVPLAN_OSMESA_FORWARD(void, glPopMatrix, (void), ())
TVPLAN_OSMESA_FORWARD(void, glPushMatrix, (void), ())
TVPLAN_OSMESA_FORWARD(void, glShadeModel, (GLenum mode), (mode))
TVPLAN_OSMESA_FORWARD(void, glVertex3d, (GLdouble x, GLdouble y, GLdouble z), (x, y, z))
TVPLAN_OSMESA_FORWARD(void, glVertexPointer, (GLint size, GLenum type, GLsizei stride, const GLvoid *ptr), (size, type, stride, ptr))
TVPLAN_OSMESA_FORWARD(void, glViewport, (GLint x, GLint y, GLsizei width, GLsizei height), (x, y, width, height))
}  // extern "C"
