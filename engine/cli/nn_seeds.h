/* nn_seeds: a list of seeds as the user writes it ("1-16", "3,7,9",
 * "1-4,10", or one number such as a batch scheduler's task id), for contact
 * sheets and fleets. */
#ifndef NN_SEEDS_H
#define NN_SEEDS_H

#include <stddef.h>
#include <stdint.h>

#include "nn_error.h"

/* The most seeds a list may give: a fleet of a million ships from one
 * command is more than anyone waits for on one machine; beyond that, spread
 * the list over machines (docs/fleets.md). */
#define NN_SEEDS_MAX 1000000

/* Parses text into *seeds (malloc'd, in the order written; free it), at most
 * `max` of them (0: NN_SEEDS_MAX). The count, or -1 with err set: "--seeds:
 * ..." naming what is wrong. */
long nn_seeds_parse(const char *text, size_t max, uint64_t **seeds, nn_error *err);

#endif
