// The snapshot type lives in core (the solvers produce it); io writes it.
#pragma once
#include "core/SnapshotData.h"
