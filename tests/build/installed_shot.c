#include <GL/gl.h>
#include <GL/osmesa.h>
#include <hgl/hgl.h>
#include <stdio.h>
/* Write a picture through the installed library's image module. */
int main(int argc, char **argv)
{
    static unsigned char buf[16 * 16 * 4];
    OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, NULL);
    if (argc < 2 || !c || !OSMesaMakeCurrent(c, buf, GL_UNSIGNED_BYTE, 16, 16))
        return 1;
    glClearColor(0.0f, 1.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    if (hglWriteColorBuffer(argv[1]) != HGL_OK) {
        fprintf(stderr, "%s\n", hglGetErrorString());
        return 1;
    }
    OSMesaDestroyContext(c);
    return 0;
}
