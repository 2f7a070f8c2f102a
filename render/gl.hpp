// OpenGL core-profile declarations. The entry points are resolved at link
// time against libOSMesa (which exports them through Mesa's shared glapi, so
// they also serve an EGL context) or, without OSMesa, libOpenGL.
#pragma once

#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/gl.h>
#include <GL/glext.h>
