# Work spread over the processes and hosts of an MPI job (OpenMPI from Debian):
# the session, and evaluation split over ranks and merged exactly.
hrlnav_library(distributed SOURCES mpi_session.cpp distributed_eval.cpp
  DEPS hrlnav::eval
  PRIVATE_DEPS MPI::MPI_CXX)
