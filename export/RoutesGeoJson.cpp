// Filled in with the routes.geojson writer and reader.
#include "export/RoutesGeoJson.hpp"
