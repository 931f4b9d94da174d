// Choices that change the inner interaction loop; shared by the case model and the physics.
#pragma once

namespace vrsph {

enum class KernelType { Cubic = 1, Wendland = 2 };
enum class ViscoType { None = 0, Artificial = 1, Laminar = 2 };
enum class DensityDiffusionType { None = 0, Molteni = 1, Fourtakas = 2, FourtakasFull = 3 };

}  // namespace vrsph
