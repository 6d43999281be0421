#pragma once
// The generators behind lampyris/cad/generate.h: each builds its B-rep from a checked spec (the
// spec's numbers are validated by the caller, generate.cpp, before it gets here). Each may throw
// Standard_Failure: generate.cpp calls them inside guardOcct.
#include <TopoDS_Shape.hxx>

#include "lampyris/cad/generate.h"

namespace lampyris::cad::detail {

// A shell of the facets (and the walls between them).
Result<TopoDS_Shape> makeReflector(const ReflectorSpec& spec);
// A closed solid.
Result<TopoDS_Shape> makePillowLens(const PillowLensSpec& spec);
// A closed solid.
Result<TopoDS_Shape> makeLightGuide(const LightGuideSpec& spec);

}  // namespace lampyris::cad::detail
