/* clock.h - the one monotonic clock of the program: what the front ends'
 * timings, the progress's pace and the vehicle-file sandbox's time limit
 * read. */
#ifndef KS_CLOCK_H
#define KS_CLOCK_H

/* the monotonic clock in milliseconds (a step of the wall clock does not
 * move it) */
double ks_now_ms(void);

#endif
