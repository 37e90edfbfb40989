// The whole state of a DEM system as a run-file checkpoint (suffusion/common/checkpoint.hpp),
// and back. A system restored from a checkpoint and then advanced is bit-identical to the run
// that wrote it (for the same thread count: the force sums are ordered by thread), because
// everything a step reads is stored, doubles as doubles:
//
//   particles.*   position, velocity, angular velocity, force and torque of the last force
//                 evaluation (the next half kick uses them), radius, mass, inertia, grain
//   neighbors.*   the Verlet list's rows, partners and contact histories, its displacement
//                 bound since the last build and its build count
//   walls.*       point, normal, velocity, servo (target, area, gain, top speed), sieve
//                 (opening, pitch), force on the wall, and each wall's contact histories
//   passed.*      the grains that passed the sieves (time, wall, mass, radius, grain)
//   system.*      gravity (set per stage), the energy watch, the contact count and force sum
//                 of the last step; time step, skin, periodic box and material constants,
//                 which must match the system restored into
//   Checkpoint::step, ::time_s   the step count and time
//
// Restore into a system made from the same inputs (the same walls, materials and settings;
// its spheres may be those of the start: the grains removed since are the checkpoint's
// passed grains). Every array is checked for presence and size first, and the system is left
// untouched when one is wrong.
#pragma once

#include "suffusion/common/checkpoint.hpp"
#include "suffusion/dem/system.hpp"

namespace suffusion::dem {

inline constexpr std::int64_t checkpoint_format_version = 2;

Checkpoint checkpoint(const DemSystem& system);

// Throws std::runtime_error naming what does not match: a missing array, an array of the
// wrong size, another format version, a checkpoint of another sphere count (spheres plus
// passed grains), wall count, time step, skin, periodic box or material.
void restore(DemSystem& system, const Checkpoint& checkpoint);

}  // namespace suffusion::dem
