// The generated C++ address map (scripts/hw/elas_hw_map.hpp) equals the
// generated JSON it is written beside, and keeps the board contract.
#include <catch2/catch.hpp>

#include <cstdint>
#include <fstream>
#include <set>
#include <string>

#include <nlohmann/json.hpp>

#include "elas_hw_map.hpp"

namespace {
nlohmann::json load() {
  std::ifstream in(ELAS_HW_MAP_JSON);
  REQUIRE(in.good());
  return nlohmann::json::parse(in);
}
}  // namespace

TEST_CASE("devices equal address_map.json", "[hw]") {
  const nlohmann::json j = load();
  const auto& devs = j.at("devices");
  REQUIRE(devs.size() == std::size(elas::hw::kDevices));
  for (std::size_t i = 0; i < devs.size(); ++i) {
    const elas::hw::Device& d = elas::hw::kDevices[i];
    INFO(d.name);
    CHECK(devs[i].at("name").get<std::string>() == d.name);
    CHECK(devs[i].at("kind").get<std::string>() == d.kind);
    CHECK(devs[i].at("base").get<std::uint32_t>() == d.base);
    CHECK(devs[i].at("size").get<std::uint32_t>() == d.size);
    CHECK(devs[i].at("irq").get<int>() == d.irq);
    CHECK(devs[i].at("gic_spi").get<int>() == d.gic_spi);
  }
  const auto& irqs = j.at("interrupts");
  REQUIRE(irqs.size() == std::size(elas::hw::kInterrupts));
  for (std::size_t i = 0; i < irqs.size(); ++i) {
    CHECK(irqs[i].at("index").get<int>() == elas::hw::kInterrupts[i].index);
    CHECK(irqs[i].at("source").get<std::string>() == elas::hw::kInterrupts[i].source);
  }
  CHECK(j.at("irq_inputs").get<int>() == elas::hw::kIrqInputs);
  CHECK(j.at("buffers").at(0).at("size").get<std::uint64_t>() == elas::hw::kBufferBytes);
  CHECK(j.at("cma_mib").get<std::uint32_t>() == elas::hw::kCmaMiB);
  CHECK(j.at("params").at("clock_hz").get<std::uint32_t>() == elas::hw::kClockHz);
}

TEST_CASE("the header keeps the board contract", "[hw]") {
  std::set<std::string> names;
  for (const elas::hw::Device& d : elas::hw::kDevices) {
    INFO(d.name);
    CHECK(names.insert(d.name).second);
    CHECK(d.size >= 4096u);
    CHECK(d.base % d.size == 0u);
    CHECK(d.base >= 0x40000000u);
    CHECK(d.base + d.size <= 0x80000000u);
    CHECK(d.gic_spi == (d.irq < 8 ? 29 + d.irq : 52 + d.irq - 8));
  }
  for (int k = 0; k < elas::hw::kPairs; ++k)
    for (const char* n : {"elas_support", "elas_dense", "elas_dma_support", "elas_dma_dense", "elas_dma_grid"})
      CHECK(names.count(n + std::to_string(k)) == 1);
  CHECK(elas::hw::kBufferBytes == 2 * elas::hw::kSetBytes);
  CHECK(elas::hw::kSetBytes == elas::hw::kFrameBytes + elas::hw::kRecordBytes + elas::hw::kGridBytes + elas::hw::kDisparityBytes);
  CHECK(elas::hw::kFrameBytes >= std::uint64_t{elas::hw::kMaxWidth} * elas::hw::kMaxHeight * 4);
}
