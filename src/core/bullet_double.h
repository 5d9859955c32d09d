#pragma once
// The one place spudsim includes Bullet's collision headers.
//
// Debian's bullet-float64 libraries are built with BT_USE_DOUBLE_PRECISION. A translation unit compiled
// without that define sees btScalar == float, links cleanly against them and then corrupts memory at run
// time, so refuse to build instead.
#include <btBulletCollisionCommon.h>

static_assert(sizeof(btScalar) == 8,
              "spudsim needs Bullet in double precision: build with `pkg-config --cflags bullet-float64` "
              "(defines BT_USE_DOUBLE_PRECISION)");
