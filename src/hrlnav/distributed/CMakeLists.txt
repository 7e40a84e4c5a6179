# Work spread over the processes and hosts of an MPI job (OpenMPI from Debian):
# the session, evaluation split over ranks and merged exactly, and the training
# loop's link to its collector processes (distributed_training.hpp, header only).
hrlnav_library(distributed SOURCES mpi_session.cpp distributed_eval.cpp
  DEPS hrlnav::eval hrlnav::skills
  PRIVATE_DEPS MPI::MPI_CXX)
