# Sourced (not run) by the scripts that start the fluid node on several MPI ranks (scripts/run.sh
# --fluid-ranks N). The one place of the scripts' mpirun options (the tests' are
# AEROELASTIC_MPIRUN in the top-level CMakeLists.txt): Open MPI stays on shared memory within the
# host (btl self,vader; pml ob1, no libfabric/UCX transports) and its runtime on loopback
# (oob_tcp_if_include lo), so no other interface is probed or used; no remote launch agent; root
# allowed; more ranks than cores allowed; no binding (the machine is shared); one OpenMP thread a
# rank unless OMP_NUM_THREADS says otherwise.
#
#   mpi_local_command N   sets the array mpi_cmd to "mpirun ... -np N"
mpi_local_command() {
  local n=$1 mpirun
  mpirun=$(command -v mpirun || true)
  # Open MPI takes its prefix from the path it was started by; /bin (Debian's merged /usr) gives
  # "/", which it refuses.
  [ "$mpirun" = /bin/mpirun ] && mpirun=/usr/bin/mpirun
  if [ -z "$mpirun" ]; then
    echo "mpirun not found: scripts/setup.sh installs openmpi-bin" >&2
    return 1
  fi
  mpi_cmd=("$mpirun" --allow-run-as-root --oversubscribe --bind-to none
           --mca pml ob1 --mca btl self,vader --mca mtl '^ofi,psm,psm2' --mca osc '^ucx'
           --mca btl_tcp_if_include lo --mca oob_tcp_if_include lo --mca plm_rsh_agent false
           -x "OMP_NUM_THREADS=${OMP_NUM_THREADS:-1}" -np "$n")
}
