// Stops a build that would use Simbody with NDEBUG defined. Debian's
// libSimTK* is built without NDEBUG, and SimTK::State's implementation has
// data members under #ifndef NDEBUG: a translation unit that sees another
// layout than the library segfaults in realizeTopology (docs/simbody-notes.md).
// stride's own build strips -DNDEBUG, and its installed CMake targets add
// -UNDEBUG (docs/extending.md); this catches any other way of building.
#pragma once
#ifdef NDEBUG
#error "stride: NDEBUG is defined, but Debian's Simbody is built without it; remove -DNDEBUG (or link the stride:: CMake targets, which add -UNDEBUG)"
#endif
