#include "elas/regs.hpp"

#include "elas/regmap_generated.hpp"

namespace elas {
namespace {
std::uint32_t u(int v) { return static_cast<std::uint32_t>(v); }
}  // namespace

std::vector<RegWrite> support_registers(int width, int height, const SupportParams& p) {
  namespace r = regmap;
  return {
      {r::REG_WIDTH, u(width), "WIDTH"},
      {r::REG_HEIGHT, u(height), "HEIGHT"},
      {r::REG_DISP_NUM, u(p.disp_num), "DISP_NUM"},
      {r::REG_MIN_CANDIDATES, u(p.min_candidates), "MIN_CANDIDATES"},
      {r::REG_M2_EXCL, u(p.m2_excl), "M2_EXCL"},
      {r::REG_RATIO, u(p.ratio), "RATIO"},
      {r::REG_INCON_THRESH, u(p.incon_thresh), "INCON_THRESH"},
      {r::REG_MIN_SUPPORT, u(p.min_support), "MIN_SUPPORT"},
      {r::REG_REDUN_DIST, u(p.redun_dist), "REDUN_DIST"},
      {r::REG_REDUN_THRESH, u(p.redun_thresh), "REDUN_THRESH"},
      {r::REG_SUPPORT_LR_EN, p.lr_en ? 1u : 0u, "SUPPORT_LR_EN"},
      {r::REG_SUPPORT_LR_THRESH, u(p.lr_thresh), "SUPPORT_LR_THRESH"},
  };
}

std::vector<RegWrite> dense_registers(int width, int height, const DenseParams& p) {
  namespace r = regmap;
  std::vector<RegWrite> w = {
      {r::REG_WIDTH, u(width), "WIDTH"},
      {r::REG_HEIGHT, u(height), "HEIGHT"},
      {r::REG_DISP_NUM, u(p.disp_num), "DISP_NUM"},
      {r::REG_GRID_SIZE, u(p.grid_size), "GRID_SIZE"},
      {r::REG_PLANE_RADIUS, u(p.plane_radius), "PLANE_RADIUS"},
      {r::REG_PEN_OUT, u(p.pen_out), "PEN_OUT"},
      {r::REG_LR_EN, p.lr_en ? 1u : 0u, "LR_EN"},
      {r::REG_LR_THRESH, u(p.lr_thresh), "LR_THRESH"},
  };
  static const char* const kPenNames[8] = {"PEN0", "PEN1", "PEN2", "PEN3", "PEN4", "PEN5", "PEN6", "PEN7"};
  for (int i = 0; i < 8; ++i) w.push_back({r::REG_PEN0 + 4u * u(i), u(p.pen[static_cast<std::size_t>(i)]), kPenNames[i]});
  return w;
}

}  // namespace elas
