#pragma once
// The atomic write lives in core (core/atomic_file.h), so that every layer uses the same one;
// this header stays for the app files that still include it by this name.
#include "core/atomic_file.h"
