/*
 * xlib_layout.c -- the sizes and field offsets of the Xlib structures softgl's GLX
 * declares in Rust (src/glx/xlib.rs), as this machine's Xlib headers lay them out.
 * Prints "Struct size N" and "Struct.field N" lines for tests/glx.rs to compare.
 */
#include <X11/Xlib.h>
#include <X11/Xutil.h>
#include <X11/extensions/XShm.h>
#include <stddef.h>
#include <stdio.h>

#define SIZE(s) printf(#s " size %zu\n", sizeof(s))
#define OFF(s, f) printf(#s "." #f " %zu\n", offsetof(s, f))

int main(void)
{
    SIZE(Visual);
    OFF(Visual, visualid);
    OFF(Visual, red_mask);
    OFF(Visual, blue_mask);
    OFF(Visual, bits_per_rgb);
    OFF(Visual, map_entries);
    SIZE(XVisualInfo);
    OFF(XVisualInfo, visual);
    OFF(XVisualInfo, visualid);
    OFF(XVisualInfo, screen);
    OFF(XVisualInfo, depth);
    OFF(XVisualInfo, red_mask);
    OFF(XVisualInfo, blue_mask);
    OFF(XVisualInfo, colormap_size);
    OFF(XVisualInfo, bits_per_rgb);
    SIZE(XImage);
    OFF(XImage, width);
    OFF(XImage, format);
    OFF(XImage, data);
    OFF(XImage, byte_order);
    OFF(XImage, depth);
    OFF(XImage, bytes_per_line);
    OFF(XImage, bits_per_pixel);
    OFF(XImage, red_mask);
    OFF(XImage, blue_mask);
    OFF(XImage, obdata);
    OFF(XImage, f.destroy_image);
    OFF(XImage, f.put_pixel);
    OFF(XImage, f.add_pixel);
    SIZE(XShmSegmentInfo);
    OFF(XShmSegmentInfo, shmseg);
    OFF(XShmSegmentInfo, shmid);
    OFF(XShmSegmentInfo, shmaddr);
    OFF(XShmSegmentInfo, readOnly);
    SIZE(XErrorEvent);
    OFF(XErrorEvent, display);
    OFF(XErrorEvent, resourceid);
    OFF(XErrorEvent, serial);
    OFF(XErrorEvent, error_code);
    OFF(XErrorEvent, request_code);
    OFF(XErrorEvent, minor_code);
    return 0;
}
