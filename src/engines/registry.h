#pragma once
// The engine registry: one row per engine (kEngines in registry.cpp; the row's type is the scene
// format's, scene/engine_catalogue.h), registered with the scene format as the program starts.
// make_engine (engines/engine.h) makes the engine a scene names from these rows.
#include "scene/engine_catalogue.h"
