// The OpenGL 3.3 core API for the console's own drawing (textures, the 3D
// view's framebuffer and shaders). Linux's libGL exports the core entry points.
#pragma once

#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/gl.h>
#include <GL/glext.h>
