// Below these sizes a parallel region costs more than it saves (fork/join and barrier per loop).
#pragma once

namespace vrsph {

constexpr int kOmpMinLight = 20000;  // per-particle updates, a few flops each
constexpr int kOmpMinHeavy = 512;    // neighbour loops

}  // namespace vrsph
