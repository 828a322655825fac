/* #fopen, #read, #write and #fclose: plain text files opened by a scene.
 * A scene may only touch files in its own folder, the current folder, or
 * folders the command line allows (--io-path), and their subfolders. */
#ifndef SCRY_LANG_FILEIO_H
#define SCRY_LANG_FILEIO_H

#include <stdbool.h>
#include <stdio.h>

#include "lang/value.h"

struct lang;

typedef enum vfile_mode { VFILE_READ, VFILE_WRITE, VFILE_APPEND } vfile_mode;

typedef struct vfile {
  FILE *fp;
  char *path;
  vfile_mode mode;
  int line; /* reading: the line of the next item, for messages */
} vfile;

/* Is path inside one of the allowed folders?  A file that does not exist
 * yet is judged by its folder. */
bool fileio_allowed(const char *path, const char *const *dirs, int n_dirs);

/* The outcome of reading one item. */
typedef enum read_result { READ_OK, READ_END, READ_BAD } read_result;

/* Reads the next string, float or vector literal (items separated by
 * commas; unary minus and exponents allowed).  READ_BAD leaves a reason
 * in err. */
read_result fileio_read(struct lang *L, vfile *f, value *out, char *err,
                        size_t errsize);
/* After an item: true when only white space remains before the end of
 * the file; a comma there is read, and keeps the file open. */
bool fileio_at_end(vfile *f);
/* Writes a value as POV-Ray does: strings as they are, floats with %g,
 * vectors as <a,b,c> followed by a space. */
void fileio_write(vfile *f, const value *v);

#endif
