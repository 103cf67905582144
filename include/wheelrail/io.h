/* wheelrail/io.h -- atomic output files and small text helpers.
 *
 * Results are never written in place: wr_afile_open() creates a temporary file
 * next to the target, and only wr_afile_commit() moves it over the target with
 * rename(2), which is atomic on POSIX file systems.  An error or an interrupt
 * calls wr_afile_abort(), which removes the temporary, so a failed run leaves
 * the previous output (or nothing) and never a half-written file.
 *
 *   wr_afile *af; FILE *fp;
 *   if (wr_afile_open("out.csv", &af, &fp, &err) == WR_OK) {
 *     fprintf(fp, "...");
 *     st = wr_afile_commit(af, &err);   // or wr_afile_abort(af)
 *   }
 */
#ifndef WHEELRAIL_IO_H
#define WHEELRAIL_IO_H

#include <stdio.h>

#include "wheelrail/status.h"

typedef struct wr_afile wr_afile;

/* Open a temporary file for `path`.  On success *fp is the stream to write.
 * Only a regular file is ever replaced: when `path` is a symbolic link (or a
 * chain of them) the write goes to the file the link names -- the temporary
 * is made in that file's directory and the link stays a link -- and when the
 * path (or the link's target) exists but is not a regular file (a device such
 * as /dev/null, a FIFO, a directory, a socket) the call refuses with WR_EIO
 * and a message saying what the path is; nothing is created.  Returns WR_EIO
 * (with err naming the path) also when the directory is not writable or a
 * link cannot be followed (a loop), WR_ENOMEM. */
wr_status wr_afile_open(const char *path, wr_afile **out, FILE **fp, wr_error *err);

/* Flush, close and rename the temporary over the target.  Frees af.  A write
 * error detected here (disk full), or a target that has become a non-regular
 * file since wr_afile_open, removes the temporary and returns WR_EIO. */
wr_status wr_afile_commit(wr_afile *af, wr_error *err);

/* Close and remove the temporary; the target is untouched.  Frees af.  NULL is a no-op. */
void wr_afile_abort(wr_afile *af);

/* Path of the temporary file (for tests). */
const char *wr_afile_tmppath(const wr_afile *af);

/* Create a directory and its parents (like mkdir -p).  WR_EIO on failure. */
wr_status wr_mkdir_p(const char *path, wr_error *err);

/* s as a decimal number and nothing else: [+-] digits [. digits] [(e|E) [+-]
 * digits] with at least one digit before the exponent; no blanks, no
 * hexadecimal, no inf or nan, no digit separators.  The strict grammar of the
 * command line's and the YAML files' numbers.  WR_OK with *out set;
 * WR_EPARSE when s is not such a number; WR_ERANGE when it is one beyond the
 * range of a double (1e999).  *out is untouched on error. */
wr_status wr_parse_decimal(const char *s, double *out);

/* s on fp with each control byte (< 0x20 but TAB, and 0x7f) written as \xNN,
 * so that text from a file or a command line quoted in a message cannot move
 * the cursor or recolour a terminal: the rule of the library's own messages
 * (the readers quote file lines so), for an application's messages. */
void wr_fputs_escaped(const char *s, FILE *fp);

#endif
