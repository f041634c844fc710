// Row-parallel loops over std::thread; no global thread pool (no global state).
#pragma once

#include <algorithm>
#include <thread>
#include <vector>

namespace elas {

// Calls body(y0, y1) on disjoint row ranges covering [0, rows).
template <class Body>
void parallel_rows(int rows, int threads, Body body) {
  if (threads <= 0) threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  threads = std::min(threads, std::max(1, rows / 8));
  if (threads <= 1) {
    body(0, rows);
    return;
  }
  std::vector<std::thread> pool;
  pool.reserve(threads);
  for (int t = 0; t < threads; ++t) {
    const int y0 = rows * t / threads, y1 = rows * (t + 1) / threads;
    pool.emplace_back([=, &body] { body(y0, y1); });
  }
  for (auto& th : pool) th.join();
}

}  // namespace elas
