#pragma once
// OpenGL 3.3 core entry points, called directly through libglvnd's libOpenGL, which
// dispatches to whatever context is current (EGL offscreen or a GLFW/GLX window).
#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/glcorearb.h>
