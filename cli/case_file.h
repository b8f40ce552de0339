/* catana CLI: the case file (JSON, comments allowed) of one span.
 *
 * Keys carry their units; the reader converts to SI once, here (mm -> m),
 * and validates everything before anyone computes or prints anything.
 * Every message names the source, the key path (arrays indexed from 0, as
 * in jq), the value and what is allowed, e.g.
 *   case.json: droppers.positions_m[3]: 61.0 is outside the span (0, 55)
 *
 * Ownership: catana_case_parse_text and catana_case_read_file return a new
 * catana_case in *out that owns all its strings and arrays; release it with
 * catana_case_free (accepts NULL).  On failure *out is NULL and nothing is
 * left allocated.  catana_case_design_input only borrows: the filled
 * catana_design_input points into the case and must not outlive it.
 */
#ifndef CATANA_CLI_CASE_FILE_H
#define CATANA_CLI_CASE_FILE_H

#include <stddef.h>

#include <catana/design.h>
#include <catana/status.h>

/* Files larger than this are refused (CATANA_ERANGE) before parsing. */
#define CATANA_CASE_FILE_MAX_BYTES ((size_t)16 * 1024 * 1024)

typedef struct {
  double mass_kg_m;
  double tension_N;
  double bending_stiffness_Nm2;
  int has_area;             /* area_mm2 given */
  double area_m2;           /* area_mm2 / 1e6; 0 when absent */
  int has_youngs_modulus;   /* youngs_modulus_Pa given */
  double youngs_modulus_Pa; /* 0 when absent */
} catana_case_wire;

typedef enum {
  CATANA_CASE_PRESAG_LIST,   /* droppers.presag_mm */
  CATANA_CASE_PRESAG_MIDSPAN /* droppers.midspan_presag_mm */
} catana_case_presag_form;

typedef struct {
  char *name;   /* "name", or the file's base name */
  char *source; /* what messages call the file */
  double gravity_m_s2;
  double span_length_m;
  double encumbrance_m;
  catana_case_wire contact_wire;
  catana_case_wire messenger_wire;
  size_t dropper_count;
  double *dropper_position_m; /* strictly increasing inside (0, l) */
  double *target_sag_mm;      /* sag, positive down, mm, as in the file */
  double *target_sag_m;       /* the same in m */
  double *target_height_m;    /* -target_sag_m: y up (method.md s. 4) */
  catana_case_presag_form presag_form;
  double midspan_presag_m;    /* PRESAG_MIDSPAN only */
  double dropper_mass_kg_m;
  double clamp_mass_contact_kg;
  double clamp_mass_messenger_kg;
  catana_steady_arm steady_arm;
  catana_method method;
  size_t modes; /* solver.modes, used by the modal method */
} catana_case;

/* Parse and validate a NUL-terminated JSON text; `source` names it in
 * messages (e.g. the file name).  CATANA_EINVAL with a message for any bad
 * content, CATANA_ENOMEM when out of memory. */
int catana_case_parse_text(const char *text, const char *source,
                           catana_case **out, catana_error *err);

/* Read `path` whole (at most CATANA_CASE_FILE_MAX_BYTES: beyond that
 * CATANA_ERANGE) and parse it; a file that cannot be read, or holds a NUL
 * byte, is CATANA_EINVAL.  The default name is the file's base name. */
int catana_case_read_file(const char *path, catana_case **out,
                          catana_error *err);

void catana_case_free(catana_case *c); /* accepts NULL */

/* The design input of the case; it borrows the case's arrays. */
void catana_case_design_input(const catana_case *c, catana_design_input *in);

/* Text name of a steady-arm model and of a method ("rigid", "exact"...). */
const char *catana_case_steady_arm_name(catana_steady_arm_model model);
const char *catana_case_method_name(catana_method method);

/* Edit distance (insertions, deletions, substitutions and adjacent
 * transpositions) between two short strings, capped: any distance above
 * `cap` is returned as cap + 1.  Used for "did you mean" hints. */
size_t catana_case_edit_distance(const char *a, const char *b, size_t cap);

#endif
