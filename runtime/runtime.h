// The tltl learning runtime in one include: policies, REPS, rollouts, trainer, point mass.
#ifndef TLTL_RUNTIME_RUNTIME_H_
#define TLTL_RUNTIME_RUNTIME_H_

#include "runtime/environment.h"      // IWYU pragma: export
#include "runtime/gaussian_update.h"  // IWYU pragma: export
#include "runtime/objective.h"        // IWYU pragma: export
#include "runtime/output_file.h"      // IWYU pragma: export
#include "runtime/parallel_for.h"     // IWYU pragma: export
#include "runtime/point_mass.h"       // IWYU pragma: export
#include "runtime/policy.h"           // IWYU pragma: export
#include "runtime/policy_run.h"       // IWYU pragma: export
#include "runtime/progress.h"         // IWYU pragma: export
#include "runtime/reps_update.h"      // IWYU pragma: export
#include "runtime/reps_weights.h"     // IWYU pragma: export
#include "runtime/rng.h"              // IWYU pragma: export
#include "runtime/rollout.h"          // IWYU pragma: export
#include "runtime/rollout_engine.h"   // IWYU pragma: export
#include "runtime/spec_reward.h"      // IWYU pragma: export
#include "runtime/status.h"           // IWYU pragma: export
#include "runtime/trainer.h"          // IWYU pragma: export
#include "runtime/training_log.h"     // IWYU pragma: export
#include "runtime/trajectory.h"       // IWYU pragma: export
#include "runtime/trajectory_csv.h"   // IWYU pragma: export
#include "runtime/types.h"            // IWYU pragma: export

#endif  // TLTL_RUNTIME_RUNTIME_H_
