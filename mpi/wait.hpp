#pragma once
// Waiting on MPI without spinning: OpenMPI's blocking calls poll at full speed (a rank waiting
// for the next generation burnt a core doing nothing), so every wait here tests its request and
// sleeps between tests, from 10 us doubling to 200 us: a rank idle for a whole generation
// wakes about 5000 times a second (well under 1 % of a core), one whose message is due
// in microseconds sees it within 10 to 20 us.
#include <mpi.h>

#include <algorithm>
#include <chrono>
#include <thread>
#include <vector>

namespace hardpoint::mpi {

// Until `done()` is true (it calls MPI_Test or MPI_Iprobe once).
template <class Done>
void wait_until(Done done) {
  auto pause = std::chrono::microseconds(10);
  while (!done()) {
    std::this_thread::sleep_for(pause);
    pause = std::min(pause * 2, std::chrono::microseconds(200));
  }
}

inline void wait(MPI_Request& request) {
  wait_until([&] {
    int flag = 0;
    MPI_Test(&request, &flag, MPI_STATUS_IGNORE);
    return flag != 0;
  });
}

inline void wait_all(std::vector<MPI_Request>& requests) {
  wait_until([&] {
    int flag = 0;
    MPI_Testall(static_cast<int>(requests.size()), requests.data(), &flag, MPI_STATUSES_IGNORE);
    return flag != 0;
  });
}

// A message from `source` with `tag` is there to receive; its status.
inline MPI_Status probe(int source, int tag) {
  MPI_Status status;
  wait_until([&] {
    int flag = 0;
    MPI_Iprobe(source, tag, MPI_COMM_WORLD, &flag, &status);
    return flag != 0;
  });
  return status;
}

}  // namespace hardpoint::mpi
