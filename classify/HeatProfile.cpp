// Filled in by the heat-profile work (class -> heat tables).
