/* wheelrail/wheelrail.h -- the whole public API of libwheelrail.
 * Each header is one concept; see docs/architecture.md for the layers. */
#ifndef WHEELRAIL_H
#define WHEELRAIL_H

#include "wheelrail/analysis.h"
#include "wheelrail/contact.h"
#include "wheelrail/creep.h"
#include "wheelrail/creeptable.h"
#include "wheelrail/csv.h"
#include "wheelrail/exact.h"
#include "wheelrail/fastsim.h"
#include "wheelrail/geometry.h"
#include "wheelrail/hertz.h"
#include "wheelrail/hunting.h"
#include "wheelrail/integrate.h"
#include "wheelrail/io.h"
#include "wheelrail/load.h"
#include "wheelrail/manchester.h"
#include "wheelrail/mbs.h"
#include "wheelrail/normal.h"
#include "wheelrail/profile.h"
#include "wheelrail/rolling.h"
#include "wheelrail/status.h"
#include "wheelrail/tables.h"
#include "wheelrail/version.h"
#include "wheelrail/wrforce.h"

#endif
