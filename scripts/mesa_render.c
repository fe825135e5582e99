/*
 * Renders textured triangles with real OpenGL (Mesa's llvmpipe through EGL surfaceless and
 * OpenGL ES 3), as an independent reference for the workbench's renderer.
 *
 * Built and driven by scripts/mesa_texture_reference.py:
 *   gcc -O2 -o mesa_render scripts/mesa_render.c -lEGL -lGLESv2
 *   mesa_render INPUT OUTPUT
 *
 * INPUT is whitespace-separated text:
 *   W H                      framebuffer size
 *   R G B A                  clear colour in [0, 1]
 *   TW TH                    texture size
 *   TW*TH lines of R G B A   the texels as bytes, bottom row first (glTexImage2D's order)
 *   FILTER WRAP_S WRAP_T     0 nearest / 1 linear; 0 repeat / 1 clamp to edge
 *   N                        vertex count (a multiple of 3: a triangle list)
 *   N lines of X Y Z W S T   clip-space position and texture coordinates
 *
 * OUTPUT receives W*H*4 bytes, RGBA, as glReadPixels returns them: the bottom row first.
 * The fragment shader is the texture function "replace": the colour is the texel.
 * Exit code 0 on success, 1 with a message on stderr otherwise.
 */
#include "mesa_offscreen.h"
#include <stdio.h>
#include <stdlib.h>

static int fail(const char *what) {
    fprintf(stderr, "mesa_render: %s\n", what);
    return 1;
}

static GLuint shader(GLenum kind, const char *src) {
    GLuint s = glCreateShader(kind);
    glShaderSource(s, 1, &src, NULL);
    glCompileShader(s);
    GLint ok = 0;
    glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        char log[1024];
        glGetShaderInfoLog(s, sizeof log, NULL, log);
        fprintf(stderr, "mesa_render: shader: %s\n", log);
        exit(1);
    }
    return s;
}

int main(int argc, char **argv) {
    if (argc != 3) return fail("usage: mesa_render INPUT OUTPUT");
    FILE *in = fopen(argv[1], "r");
    if (!in) return fail("cannot open the input");
    int w, h, tw, th, filter, wrap_s, wrap_t, n;
    float clear[4];
    if (fscanf(in, "%d %d %f %f %f %f %d %d", &w, &h, &clear[0], &clear[1], &clear[2],
               &clear[3], &tw, &th) != 8 || w <= 0 || h <= 0 || tw <= 0 || th <= 0)
        return fail("bad header");
    unsigned char *texels = malloc((size_t)tw * th * 4);
    for (int i = 0; i < tw * th * 4; i++) {
        int v;
        if (fscanf(in, "%d", &v) != 1) return fail("bad texel");
        texels[i] = (unsigned char)v;
    }
    if (fscanf(in, "%d %d %d %d", &filter, &wrap_s, &wrap_t, &n) != 4 || n <= 0 || n % 3)
        return fail("bad sampler or vertex count");
    float *verts = malloc((size_t)n * 6 * sizeof(float));
    for (int i = 0; i < n * 6; i++)
        if (fscanf(in, "%f", &verts[i]) != 1) return fail("bad vertex");
    fclose(in);

    const char *offscreen = mesa_offscreen(w, h);
    if (offscreen) return fail(offscreen);

    GLuint tex;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, tw, th, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    GLint f = filter ? GL_LINEAR : GL_NEAREST;
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, f);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, f);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, wrap_s ? GL_CLAMP_TO_EDGE : GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, wrap_t ? GL_CLAMP_TO_EDGE : GL_REPEAT);

    const char *vs = "#version 300 es\n"
                     "layout(location = 0) in vec4 clip;\n"
                     "layout(location = 1) in vec2 st;\n"
                     "out vec2 v_st;\n"
                     "void main() { gl_Position = clip; v_st = st; }\n";
    const char *fs = "#version 300 es\n"
                     "precision highp float;\n"
                     "uniform sampler2D tex;\n"
                     "in vec2 v_st;\n"
                     "out vec4 colour;\n"
                     "void main() { colour = texture(tex, v_st); }\n";
    GLuint prog = glCreateProgram();
    glAttachShader(prog, shader(GL_VERTEX_SHADER, vs));
    glAttachShader(prog, shader(GL_FRAGMENT_SHADER, fs));
    glLinkProgram(prog);
    GLint linked = 0;
    glGetProgramiv(prog, GL_LINK_STATUS, &linked);
    if (!linked) return fail("program does not link");
    glUseProgram(prog);
    glUniform1i(glGetUniformLocation(prog, "tex"), 0);

    GLuint vao, vbo;
    glGenVertexArrays(1, &vao);
    glBindVertexArray(vao);
    glGenBuffers(1, &vbo);
    glBindBuffer(GL_ARRAY_BUFFER, vbo);
    glBufferData(GL_ARRAY_BUFFER, (GLsizeiptr)n * 6 * sizeof(float), verts, GL_STATIC_DRAW);
    glVertexAttribPointer(0, 4, GL_FLOAT, GL_FALSE, 6 * sizeof(float), (void *)0);
    glVertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, 6 * sizeof(float),
                          (void *)(4 * sizeof(float)));
    glEnableVertexAttribArray(0);
    glEnableVertexAttribArray(1);

    glViewport(0, 0, w, h);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glClearColor(clear[0], clear[1], clear[2], clear[3]);
    glClearDepthf(1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glDrawArrays(GL_TRIANGLES, 0, n);

    unsigned char *pixels = malloc((size_t)w * h * 4);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    if (glGetError() != GL_NO_ERROR) return fail("OpenGL error");
    FILE *out = fopen(argv[2], "wb");
    if (!out || fwrite(pixels, 1, (size_t)w * h * 4, out) != (size_t)w * h * 4)
        return fail("cannot write the output");
    fclose(out);
    fprintf(stderr, "mesa_render: %s\n", (const char *)glGetString(GL_RENDERER));
    return 0;
}
