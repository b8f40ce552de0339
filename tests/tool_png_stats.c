/* Test helper for tests/cli_browser.sh: reads a PNG with libpng and prints
 *   width height ink_fraction dark_top dark_bottom levels
 * ink_fraction: share of pixels that are not near-white (any channel below
 * 235); dark_top / dark_bottom: pixels darker than 100 (mean of the
 * channels) in the top and bottom halves; levels: distinct grey levels
 * (mean of the channels, 0..255) that occur.  Exit 1 when the file cannot be
 * read as a PNG. */
#include <png.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int main(int argc, char **argv) {
  if (argc != 2) {
    fprintf(stderr, "usage: tool_png_stats FILE.png\n");
    return 2;
  }
  png_image img;
  memset(&img, 0, sizeof img);
  img.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&img, argv[1])) {
    fprintf(stderr, "%s: %s\n", argv[1], img.message);
    return 1;
  }
  img.format = PNG_FORMAT_RGB;
  size_t size = PNG_IMAGE_SIZE(img);
  unsigned char *px = malloc(size);
  if (!px || !png_image_finish_read(&img, NULL, px, 0, NULL)) {
    fprintf(stderr, "%s: %s\n", argv[1], px ? img.message : "out of memory");
    free(px);
    png_image_free(&img);
    return 1;
  }
  size_t ink = 0, dark_top = 0, dark_bottom = 0;
  int seen[256] = {0};
  for (size_t y = 0; y < img.height; ++y)
    for (size_t x = 0; x < img.width; ++x) {
      const unsigned char *p = px + 3 * (y * img.width + x);
      int grey = (p[0] + p[1] + p[2]) / 3;
      seen[grey] = 1;
      if (p[0] < 235 || p[1] < 235 || p[2] < 235)
        ink++;
      if (grey < 100) {
        if (2 * y < img.height)
          dark_top++;
        else
          dark_bottom++;
      }
    }
  int levels = 0;
  for (int i = 0; i < 256; ++i)
    levels += seen[i];
  printf("%u %u %.6f %zu %zu %d\n", (unsigned)img.width, (unsigned)img.height,
         (double)ink / ((double)img.width * (double)img.height), dark_top,
         dark_bottom, levels);
  free(px);
  return 0;
}
