/* wheelrail/csv.h -- the one CSV field writer of every output table.
 *
 * Text fields follow RFC 4180 (sec. 2, rules 5-7): a field holding a comma, a
 * double quote, a carriage return or a line feed is enclosed in double quotes
 * and each double quote inside it is doubled, so a name such as
 * `B, "soft"<LF>x` stays one field of one row for every CSV reader (Python's
 * csv module, spreadsheets, pandas).  Other control bytes (0x01-0x1f except
 * TAB, CR, LF, and 0x7f) have no place in a table: such a field is refused
 * (WR_EINVAL) and written empty, so the row keeps its columns.  Numbers are
 * written with a given number of significant digits; a non-finite number is
 * an empty field (the tables' convention for "no value").
 *
 *   wr_csv_field(fp, 0, model_name);        // first field of the row
 *   wr_csv_number(fp, 1, speed_kmh, 9);     // ",<number>"
 *   fputc('\n', fp);
 */
#ifndef WHEELRAIL_CSV_H
#define WHEELRAIL_CSV_H

#include <stdio.h>

#include "wheelrail/status.h"

/* WR_OK when s can be written as a field (quoted or not), WR_EINVAL when it
 * holds a control byte other than TAB, CR, LF (or s is NULL). */
wr_status wr_csv_check_text(const char *s);

/* 1 when the field must be quoted (it holds ',', '"', CR or LF), else 0. */
int wr_csv_needs_quotes(const char *s);

/* Write the text field s, preceded by ',' when sep is non-zero, quoted when
 * needed.  WR_EINVAL (the field written empty) when wr_csv_check_text refuses
 * it; WR_EIO when the stream reports an error. */
wr_status wr_csv_field(FILE *fp, int sep, const char *s);

/* Write v with `digits` significant digits (printf "%.*g", digits in 1 ... 17),
 * preceded by ',' when sep is non-zero; empty when v is not finite. */
void wr_csv_number(FILE *fp, int sep, double v, int digits);

#endif
