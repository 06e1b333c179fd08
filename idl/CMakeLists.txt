# idl: the DDS contract and the aero_transport library (foundation issue)
