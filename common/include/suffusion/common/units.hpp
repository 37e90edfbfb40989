// Units and sign conventions of suffusion, stated once.
//
// Inside the code every quantity is SI: Pa, m, s, kg, m/s, kg/m^3. Scene files may use the
// engineering unit a key declares (kPa for stresses, minutes for laboratory schedules); the
// factor that takes a file value to SI is declared beside the key in its schema, from the
// constants below, and applied once when the scene is loaded.
//
// Sign convention (soil mechanics): compression positive for stresses and strains; the
// hydraulic gradient i is positive in the direction of flow; an erosion rate is the positive
// mass of fines detached per unit time.
#pragma once

namespace suffusion::units {

inline constexpr double pascal = 1.0;
inline constexpr double kilopascal = 1.0e3;  // Pa
inline constexpr double second = 1.0;
inline constexpr double minute = 60.0;       // s
inline constexpr double hour = 3600.0;       // s
inline constexpr double metre_per_second = 1.0;
inline constexpr double kilogram_per_cubic_metre = 1.0;

}  // namespace suffusion::units
