/* catana-bench: the maintenance rows (issue 7): adjustment from a survey
 * and the tolerance Monte Carlo. */
#ifndef CATANA_BENCH_MAINTENANCE_H
#define CATANA_BENCH_MAINTENANCE_H

/* Prints the rows; 0, or 1 when a call failed. */
int bench_maintenance(int quick);

#endif
