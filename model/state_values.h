// The value an element keeps in a State's cache entry or discrete variable,
// which it allocated itself as a SimTK::Value<T>. Simbody's Value<T>::downcast
// checks the type with a dynamic_cast (about 90 instructions with Debian's
// build); elements read their entries several times per realization, and the
// type is known by construction, so these are static casts.
#pragma once
#include <Simbody.h>

namespace stride {

template <class T>
const T& stateValue(const SimTK::AbstractValue& v) {
    return static_cast<const SimTK::Value<T>&>(v).get();
}

template <class T>
T& updStateValue(SimTK::AbstractValue& v) {
    return static_cast<SimTK::Value<T>&>(v).upd();
}

}  // namespace stride
