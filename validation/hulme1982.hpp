// Floating hemisphere of radius a in deep water: added mass and damping of Hulme (1982), "The wave
// forces acting on a floating hemisphere undergoing forced periodic oscillations", J. Fluid Mech.
// 121, 443-463 (doi:10.1017/S0022112082001980), tables 1 (heave) and 2 (surge), as transcribed
// in the public test suites of MarineHydro.jl (heave: K a, A, B) and of a Python comparison
// script (surge: K a, A; B up to K a = 1.4 only, the rest of that column was not available to us).
// Nondimensional: A / (rho 2/3 pi a^3), B / (rho 2/3 pi a^3 omega); K a = omega^2 a / g.
#pragma once

namespace heavesim::validation {

struct HulmeRow {
  double Ka, A, B;  // B < 0: not available
};

inline constexpr HulmeRow kHulmeHeave[] = {
    {0.05, 0.8764, 0.1036}, {0.1, 0.8627, 0.1816}, {0.2, 0.7938, 0.2793}, {0.3, 0.7157, 0.3254},
    {0.4, 0.6452, 0.3410},  {0.5, 0.5861, 0.3391}, {0.6, 0.5381, 0.3271}, {0.7, 0.4999, 0.3098},
    {0.8, 0.4698, 0.2899},  {0.9, 0.4464, 0.2691}, {1.0, 0.4284, 0.2484}, {1.2, 0.4047, 0.2096},
    {1.4, 0.3924, 0.1756},  {1.6, 0.3871, 0.1469}, {1.8, 0.3864, 0.1229}, {2.0, 0.3884, 0.1031},
    {2.5, 0.3988, 0.0674},  {3.0, 0.4111, 0.0452}, {4.0, 0.4322, 0.0219}, {5.0, 0.4471, 0.0116},
};

inline constexpr HulmeRow kHulmeSurge[] = {
    {0.1, 0.5223, 0.0010}, {0.2, 0.5515, 0.0082}, {0.3, 0.5848, 0.0255}, {0.4, 0.6175, 0.0557},
    {0.5, 0.6439, 0.0987}, {0.6, 0.6586, 0.1516}, {0.7, 0.6682, 0.2092}, {0.8, 0.6421, 0.2653},
    {0.9, 0.6127, 0.3145}, {1.0, 0.5740, 0.3535}, {1.2, 0.4860, 0.3978}, {1.4, 0.4038, 0.4060},
    {1.6, 0.3371, -1.0},   {1.8, 0.2866, -1.0},   {2.0, 0.2493, -1.0},   {2.5, 0.1961, -1.0},
    {3.0, 0.1720, -1.0},   {4.0, 0.1620, -1.0},   {5.0, 0.1679, -1.0},
};

}  // namespace heavesim::validation
