# fluid_node: filled in by its issue
