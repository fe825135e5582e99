/*
 * The peer benchmark: the bench scene of `cg-workbench bench` rendered by real OpenGL (Mesa's
 * llvmpipe through EGL surfaceless and OpenGL ES 3), frame by frame as the workbench renders
 * it, so that the two frame times can be compared in the same minutes.
 *
 * Built and driven by scripts/peer_bench.py:
 *   gcc -O2 -o mesa_bench scripts/mesa_bench.c -lEGL -lGLESv2
 *   LP_NUM_THREADS=2 mesa_bench SCENE [OUTPUT]
 *
 * SCENE is written by `cargo run --release -p cg-core --example peer_scene` (the format is in
 * core/examples/peer_scene.rs): the mesh in model coordinates, per frame the matrices the
 * workbench uses, the eye, the light, the material and the clear colour.
 *
 * Each frame: set the frame's matrices, glClear (colour and depth), one glDrawElements of the
 * mesh (back faces culled, depth test GL_LESS), glReadPixels of the RGBA8 colour buffer into
 * memory (which waits for the frame), as the workbench's frame ends with its colour buffer in
 * memory. The fragment shader is the bench's per-fragment Phong:
 *   ambient + max(n·l, 0)·diffuse + max(l·r, 0)^shininess·specular,  r = 2(n·v)n − v,
 * with n, l, v normalised per fragment. One untimed warm-up frame (frame 0) comes first, as in
 * `cg-workbench bench`.
 *
 * Prints one line of JSON: the frame times (p50, p90, min in ms), the covered pixels of the
 * last frame (those that differ from the clear colour), the renderer's name. OUTPUT, if given,
 * receives the last frame as W*H*4 bytes of RGBA, bottom row first.
 * Exit code 0 on success, 1 with a message on stderr otherwise.
 */
#include "mesa_offscreen.h"
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

static int fail(const char *what) {
    fprintf(stderr, "mesa_bench: %s\n", what);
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
        fprintf(stderr, "mesa_bench: shader: %s\n", log);
        exit(1);
    }
    return s;
}

static double now_ms(void) {
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return t.tv_sec * 1e3 + t.tv_nsec / 1e6;
}

static int cmp_double(const void *a, const void *b) {
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* The percentile as `cg-workbench bench` takes it: the sorted sample at round((n-1)·p). */
static double percentile(const double *sorted, int n, double p) {
    int i = (int)((n - 1) * p + 0.5);
    return sorted[i < n ? i : n - 1];
}

static int read_all(FILE *f, void *dst, size_t bytes) {
    return fread(dst, 1, bytes, f) == bytes;
}

int main(int argc, char **argv) {
    if (argc < 2 || argc > 3) return fail("usage: mesa_bench SCENE [OUTPUT]");
    FILE *in = fopen(argv[1], "rb");
    if (!in) return fail("cannot open the scene");
    char magic[8];
    uint32_t head[5];
    float consts[20];
    if (!read_all(in, magic, 8) || memcmp(magic, "CGPEER01", 8) != 0 ||
        !read_all(in, head, sizeof head) || !read_all(in, consts, sizeof consts))
        return fail("not a scene of peer_scene");
    int w = (int)head[0], h = (int)head[1], frames = (int)head[2];
    uint32_t nv = head[3], nt = head[4];
    if (w <= 0 || h <= 0 || w > 16384 || h > 16384 || frames <= 0 || frames > 100000 ||
        nv == 0 || nt == 0 || nv > (1u << 26) || nt > (1u << 26))
        return fail("bad header");
    const float *clear = consts, *eye = consts + 4, *light = consts + 7, *ambient = consts + 10,
                *diffuse = consts + 13, *specular = consts + 16, shininess = consts[19];
    float *mats = malloc((size_t)frames * 41 * sizeof(float));
    float *verts = malloc((size_t)nv * 6 * sizeof(float));
    uint32_t *tris = malloc((size_t)nt * 3 * sizeof(uint32_t));
    if (!mats || !verts || !tris) return fail("out of memory");
    if (!read_all(in, mats, (size_t)frames * 41 * sizeof(float)) ||
        !read_all(in, verts, (size_t)nv * 6 * sizeof(float)) ||
        !read_all(in, tris, (size_t)nt * 3 * sizeof(uint32_t)))
        return fail("the scene is cut short");
    fclose(in);
    for (size_t i = 0; i < (size_t)nt * 3; i++)
        if (tris[i] >= nv) return fail("a triangle names a vertex that does not exist");

    const char *offscreen = mesa_offscreen(w, h);
    if (offscreen) return fail(offscreen);

    const char *vs = "#version 300 es\n"
                     "layout(location = 0) in vec3 position;\n"
                     "layout(location = 1) in vec3 normal;\n"
                     "uniform mat4 clip_from_model;\n"
                     "uniform mat4 world_from_model;\n"
                     "uniform mat3 normal_matrix;\n"
                     "out vec3 v_world;\n"
                     "out vec3 v_normal;\n"
                     "void main() {\n"
                     "  gl_Position = clip_from_model * vec4(position, 1.0);\n"
                     "  v_world = (world_from_model * vec4(position, 1.0)).xyz;\n"
                     "  vec3 n = normal_matrix * normal;\n"
                     "  v_normal = dot(n, n) > 0.0 ? normalize(n) : n;\n"
                     "}\n";
    const char *fs = "#version 300 es\n"
                     "precision highp float;\n"
                     "uniform vec3 eye;\n"
                     "uniform vec3 light;\n"
                     "uniform vec3 ambient;\n"
                     "uniform vec3 diffuse;\n"
                     "uniform vec3 specular;\n"
                     "uniform float shininess;\n"
                     "in vec3 v_world;\n"
                     "in vec3 v_normal;\n"
                     "out vec4 colour;\n"
                     "void main() {\n"
                     "  vec3 n = normalize(v_normal);\n"
                     "  vec3 v = normalize(eye - v_world);\n"
                     "  vec3 l = normalize(light - v_world);\n"
                     "  vec3 r = 2.0 * dot(n, v) * n - v;\n"
                     "  float s = pow(max(dot(l, r), 0.0), shininess);\n"
                     "  colour = vec4(ambient + max(dot(n, l), 0.0) * diffuse + s * specular,"
                     " 1.0);\n"
                     "}\n";
    GLuint prog = glCreateProgram();
    glAttachShader(prog, shader(GL_VERTEX_SHADER, vs));
    glAttachShader(prog, shader(GL_FRAGMENT_SHADER, fs));
    glLinkProgram(prog);
    GLint linked = 0;
    glGetProgramiv(prog, GL_LINK_STATUS, &linked);
    if (!linked) return fail("program does not link");
    glUseProgram(prog);
    GLint u_clip = glGetUniformLocation(prog, "clip_from_model");
    GLint u_world = glGetUniformLocation(prog, "world_from_model");
    GLint u_normal = glGetUniformLocation(prog, "normal_matrix");
    glUniform3fv(glGetUniformLocation(prog, "eye"), 1, eye);
    glUniform3fv(glGetUniformLocation(prog, "light"), 1, light);
    glUniform3fv(glGetUniformLocation(prog, "ambient"), 1, ambient);
    glUniform3fv(glGetUniformLocation(prog, "diffuse"), 1, diffuse);
    glUniform3fv(glGetUniformLocation(prog, "specular"), 1, specular);
    glUniform1f(glGetUniformLocation(prog, "shininess"), shininess);

    GLuint vao, buf[2];
    glGenVertexArrays(1, &vao);
    glBindVertexArray(vao);
    glGenBuffers(2, buf);
    glBindBuffer(GL_ARRAY_BUFFER, buf[0]);
    glBufferData(GL_ARRAY_BUFFER, (GLsizeiptr)nv * 6 * sizeof(float), verts, GL_STATIC_DRAW);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), (void *)0);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float),
                          (void *)(3 * sizeof(float)));
    glEnableVertexAttribArray(0);
    glEnableVertexAttribArray(1);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buf[1]);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, (GLsizeiptr)nt * 3 * sizeof(uint32_t), tris,
                 GL_STATIC_DRAW);

    glViewport(0, 0, w, h);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glFrontFace(GL_CCW);
    glClearColor(clear[0], clear[1], clear[2], clear[3]);
    glClearDepthf(1.0f);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);

    unsigned char *pixels = malloc((size_t)w * h * 4);
    double *ms = malloc((size_t)frames * sizeof(double));
    if (!pixels || !ms) return fail("out of memory");
    for (int k = -1; k < frames; k++) {
        int i = k < 0 ? 0 : k; /* frame 0 once untimed, then frames 0 .. frames-1 */
        const float *m = mats + (size_t)i * 41;
        double t0 = now_ms();
        glUniformMatrix4fv(u_clip, 1, GL_FALSE, m);
        glUniformMatrix4fv(u_world, 1, GL_FALSE, m + 16);
        glUniformMatrix3fv(u_normal, 1, GL_FALSE, m + 32);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glDrawElements(GL_TRIANGLES, (GLsizei)(nt * 3), GL_UNSIGNED_INT, (void *)0);
        glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
        double t1 = now_ms();
        if (k >= 0) ms[k] = t1 - t0;
    }
    if (glGetError() != GL_NO_ERROR) return fail("OpenGL error");
    unsigned char bg[4];
    for (int c = 0; c < 4; c++) {
        /* The clear colour as an RGBA8 buffer stores it: round(255·c). */
        float v = clear[c] < 0 ? 0 : clear[c] > 1 ? 1 : clear[c];
        bg[c] = (unsigned char)(v * 255.0f + 0.5f);
    }
    long covered = 0;
    for (size_t p = 0; p < (size_t)w * h; p++)
        if (memcmp(pixels + 4 * p, bg, 4) != 0) covered++;
    if (argc == 3) {
        FILE *out = fopen(argv[2], "wb");
        if (!out || fwrite(pixels, 1, (size_t)w * h * 4, out) != (size_t)w * h * 4)
            return fail("cannot write the output");
        fclose(out);
    }
    qsort(ms, (size_t)frames, sizeof(double), cmp_double);
    printf("{\"p50_ms\": %.4f, \"p90_ms\": %.4f, \"min_ms\": %.4f, \"frames\": %d, "
           "\"triangles\": %u, \"covered_pixels\": %ld, \"width\": %d, \"height\": %d, "
           "\"renderer\": \"%s\"}\n",
           percentile(ms, frames, 0.5), percentile(ms, frames, 0.9), ms[0], frames, nt, covered,
           w, h, (const char *)glGetString(GL_RENDERER));
    return 0;
}
