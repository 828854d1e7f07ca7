// torquesize: umbrella header.
#ifndef TORQUESIZE_H
#define TORQUESIZE_H

#include "torquesize/catalog.h"
#include "torquesize/drivetrain.h"
#include "torquesize/dynamics.h"
#include "torquesize/model.h"
#include "torquesize/forward.h"
#include "torquesize/ik.h"
#include "torquesize/modes.h"
#include "torquesize/stiffness.h"
#include "torquesize/simulate.h"
#include "torquesize/stop.h"
#include "torquesize/optimize.h"
#include "torquesize/parts.h"
#include "torquesize/path.h"
#include "torquesize/report.h"
#include "torquesize/select.h"
#include "torquesize/sizing.h"
#include "torquesize/sweep.h"
#include "torquesize/montecarlo.h"
#include "torquesize/regressor.h"
#include "torquesize/status.h"
#include "torquesize/trajectory.h"
#include "torquesize/waypoints.h"
#include "torquesize/worst.h"
#include "torquesize/reach.h"

#endif  // TORQUESIZE_H
