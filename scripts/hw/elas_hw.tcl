# elas_hw: the one source of the SoC's hardware facts — options of the
# Vivado flow, the devices of each accelerator pair (names, base addresses,
# register windows, DMA HP ports), the IRQ_F2P order and the u-dma-buf
# layout. The block design (scripts/vivado/block_design.tcl), the generated
# address map (address_map.json, elas_hw_map.hpp), the device-tree fragment
# (system-user.dtsi) and the tests all read it from here. Board contract:
# docs/hardware.md.
#
# Plain Tcl 8.5 (Vivado's interpreter): no lmap, try, throw, dict map.

namespace eval elas_hw {
  variable version 1

  # name default check description (checks: proc names below)
  variable options {
    part           xc7z045ffg900-2 part       "FPGA part"
    board          auto            board      "board part: auto (get_board_parts *zc706*), none (PS7 preset ZC706 without board files) or a board part VLNV"
    clock_mhz      200             clock      "PL clock FCLK_CLK0 in MHz"
    num_disp       128             num_disp   "synthesis D of both cores"
    support_window 9               support_w  "support census window Ws"
    dense_window   5               dense_w    "dense census window Wd"
    dense_lut_lanes auto           lut_lanes  "dense Hamming lanes with their first adder level in LUTs instead of DSP slices (elas_dense LutLanes): auto (0 when the all-DSP build fits the XC7Z045's 900 DSP48E1, else 3/4 of D) or 0..D"
    max_width      2048            max_width  "MaxWidth of both cores (power of two)"
    max_height     2047            max_height "MaxHeight of both cores"
    pairs          1               pairs      "accelerator pairs (support + dense + 3 DMAs each): 1 or 2"
    out            ""              out        "output directory (default: build/vivado of the repository)"
    flow           all             flow       "ooc (each core out of context), bd (project and block design), impl (bd, synthesis, implementation, bitstream, XSA) or all (ooc then impl)"
    jobs           2               jobs       "parallel Vivado jobs"
  }

  # Board contract (docs/hardware.md): windows, base addresses, IRQ order.
  variable core_base   0x43C00000
  variable dma_base    0x40400000
  variable window_size 0x10000
  variable ddr_base    0x00000000
  variable ddr_size    0x40000000
  variable pair_irq_stride 8
  variable page 4096
}

set elas_hw::root [file normalize [file join [file dirname [info script]] .. ..]]

# ---- option checks: each returns the normalised value or errors --------------
proc elas_hw::int_in {name v lo hi} {
  if {![string is integer -strict $v]} { error "option -$name: '$v' is not an integer" }
  if {$v < $lo || $v > $hi} { error "option -$name: $v is outside $lo..$hi" }
  return [expr {$v + 0}]
}
proc elas_hw::check_part {v}  { if {$v eq ""} { error "option -part: empty" }; return $v }
proc elas_hw::check_board {v} { if {$v eq ""} { error "option -board: empty (use auto or none)" }; return $v }
proc elas_hw::check_clock {v} {
  if {![string is double -strict $v] || $v < 10 || $v > 250} {
    error "option -clock_mhz: '$v' is not a frequency in 10..250 MHz"
  }
  return $v
}
proc elas_hw::check_num_disp {v} { return [int_in num_disp $v 16 256] }
proc elas_hw::odd_in {name v lo hi} {
  set v [int_in $name $v $lo $hi]
  if {$v % 2 == 0} { error "option -$name: $v is not odd" }
  return $v
}
proc elas_hw::check_support_w {v} { return [odd_in support_window $v 5 13] }
proc elas_hw::check_dense_w {v}   { return [odd_in dense_window $v 3 9] }
proc elas_hw::check_max_width {v} {
  set v [int_in max_width $v 16 4096]
  if {$v & ($v - 1)} { error "option -max_width: $v is not a power of two" }
  return $v
}
proc elas_hw::check_lut_lanes {v} {
  if {$v eq "auto"} { return $v }
  return [int_in dense_lut_lanes $v 0 256]
}
proc elas_hw::check_max_height {v} { return [int_in max_height $v 16 4095] }
proc elas_hw::check_pairs {v} {
  if {$v ne "1" && $v ne "2"} { error "option -pairs: '$v' is not 1 or 2" }
  return $v
}
proc elas_hw::check_out {v}  { return $v }
proc elas_hw::check_flow {v} {
  if {[lsearch -exact {ooc bd impl all} $v] < 0} { error "option -flow: '$v' is not ooc, bd, impl or all" }
  return $v
}
proc elas_hw::check_jobs {v} { return [int_in jobs $v 1 64] }

proc elas_hw::usage {} {
  variable options
  set s "options (-name value):"
  foreach {name def check desc} $options {
    append s [format "\n  -%-15s %s (default: %s)" $name $desc [expr {$def eq "" ? "none" : $def}]]
  }
  return $s
}

# argv (a list) -> params dict with every option. Errors name the option.
proc elas_hw::parse_options {argv} {
  variable options
  variable root
  set p [dict create]
  foreach {name def check desc} $options { dict set p $name $def }
  set seen {}
  while {[llength $argv]} {
    set flag [lindex $argv 0]
    if {$flag eq "-help" || $flag eq "--help"} { error "[usage]" }
    if {![string match -* $flag]} { error "unexpected argument '$flag' (options are -name value)" }
    set name [string range $flag 1 end]
    if {![dict exists $p $name]} { error "unknown option '$flag'\n[usage]" }
    if {[llength $argv] < 2} { error "option $flag: missing value" }
    if {[lsearch -exact $seen $name] >= 0} { error "option $flag given twice" }
    lappend seen $name
    dict set p $name [lindex $argv 1]
    set argv [lrange $argv 2 end]
  }
  foreach {name def check desc} $options { dict set p $name [check_$check [dict get $p $name]] }
  if {[dict get $p out] eq ""} { dict set p out [file join $root build vivado] }
  dict set p out [file normalize [dict get $p out]]
  # the cores' own limits (SPEC §2, docs/registers.md START checks)
  set ws [dict get $p support_window]
  if {[dict get $p max_height] < $ws} { error "option -max_height: below the support window $ws" }
  set d [dict get $p num_disp]
  if {[dict get $p dense_lut_lanes] eq "auto"} {
    dict set p dense_lut_lanes [expr {[dsp_estimate [dict get $p pairs] $d 0] <= 900 ? 0 : 3 * $d / 4}]
  } elseif {[dict get $p dense_lut_lanes] > $d} {
    error "option -dense_lut_lanes: [dict get $p dense_lut_lanes] is above -num_disp $d"
  }
  return $p
}

# DSP48E1 of a build from the Yosys estimates at Ws 9, Wd 5
# (docs/hardware-resources.md): per pair 299 (support) + 278 (dense) at
# D = 128, linear in D, less about 1.43 per dense lane whose first adder
# level is in LUTs (lut_lanes).
proc elas_hw::dsp_estimate {pairs num_disp lut_lanes} {
  return [expr {round($pairs * (577.0 * $num_disp / 128 - 1.43 * $lut_lanes))}]
}

# Derived synthesis parameters of each core, the module parameter names of
# rtl/wrap/*_wrap.v: everything the block design sets on the cells.
proc elas_hw::core_params {p kind} {
  set common [list MaxWidth [dict get $p max_width] MaxHeight [dict get $p max_height] \
                   NumDisp [dict get $p num_disp]]
  if {$kind eq "support"} {
    return [concat $common [list SupportWindow [dict get $p support_window] InconWin 4 RedunDistMax 8]]
  }
  return [concat $common [list DenseWindow [dict get $p dense_window] \
                               MaxGridCols [expr {[dict get $p max_width] / 4}] MaxPlaneRadius 7 \
                               LutLanes [dict get $p dense_lut_lanes]]]
}
proc elas_hw::clock_hz {p} { return [expr {round([dict get $p clock_mhz] * 1e6)}] }

# ---- devices and interrupts ---------------------------------------------------
# One dict per device: name kind pair base size cell ip hp uio_irq
#   kind: support_core dense_core dma_support dma_dense dma_grid
#   hp: the S_AXI_HP port a DMA's masters use (support DMA on HP 2k, dense
#       and grid DMAs on HP 2k+1: pixel reads of both cores never share one
#       64-bit port), -1 for cores.
proc elas_hw::devices {pairs} {
  variable core_base
  variable dma_base
  variable window_size
  set devs {}
  for {set k 0} {$k < $pairs} {incr k} {
    set i 0
    foreach kind {support_core dense_core} name [list elas_support$k elas_dense$k] {
      lappend devs [dict create name $name kind $kind pair $k \
        base [expr {$core_base + (2 * $k + $i) * $window_size}] size [expr {$window_size}] hp -1]
      incr i
    }
    set i 0
    foreach kind {dma_support dma_dense dma_grid} name [list elas_dma_support$k elas_dma_dense$k elas_dma_grid$k] \
            hp [list [expr {2 * $k}] [expr {2 * $k + 1}] [expr {2 * $k + 1}]] {
      lappend devs [dict create name $name kind $kind pair $k \
        base [expr {$dma_base + (3 * $k + $i) * $window_size}] size [expr {$window_size}] hp $hp]
      incr i
    }
  }
  return $devs
}

# IRQ_F2P inputs in order: dicts index cell pin uio (the device whose UIO
# node carries it, "" if none). Per pair k at 8k + 0..6.
proc elas_hw::interrupts {pairs} {
  variable pair_irq_stride
  set irqs {}
  for {set k 0} {$k < $pairs} {incr k} {
    set b [expr {$pair_irq_stride * $k}]
    foreach {off cell pin uio} [list \
        0 elas_support$k     irq_o         elas_support$k \
        1 elas_dma_support$k s2mm_introut  elas_dma_support$k \
        2 elas_dense$k       irq_o         elas_dense$k \
        3 elas_dma_dense$k   s2mm_introut  elas_dma_dense$k \
        4 elas_dma_grid$k    mm2s_introut  elas_dma_grid$k \
        5 elas_dma_support$k mm2s_introut  "" \
        6 elas_dma_dense$k   mm2s_introut  ""] {
      lappend irqs [dict create index [expr {$b + $off}] cell $cell pin $pin uio $uio]
    }
  }
  return $irqs
}
# Concat inputs: the highest index + 1 (gaps are tied to 0).
proc elas_hw::irq_inputs {pairs} {
  set n 0
  foreach q [interrupts $pairs] { if {[dict get $q index] + 1 > $n} { set n [expr {[dict get $q index] + 1}] } }
  return $n
}
# IRQ_F2P[i] -> device-tree interrupt specifier (GIC SPI, level high):
# 0..7 are SPI 29..36 (GIC 61..68), 8..15 are SPI 52..59 (GIC 84..91).
proc elas_hw::gic_spi {index} {
  if {$index < 0 || $index > 15} { error "IRQ_F2P index $index outside 0..15" }
  return [expr {$index < 8 ? 29 + $index : 52 + $index - 8}]
}
proc elas_hw::uio_irq {pairs name} {
  foreach q [interrupts $pairs] { if {[dict get $q uio] eq $name} { return [dict get $q index] } }
  error "device $name has no UIO interrupt"
}

# ---- u-dma-buf layout (one buffer per pair, two sets for pipelining) ---------
proc elas_hw::round_up {n unit} { return [expr {($n + $unit - 1) / $unit * $unit}] }
proc elas_hw::ceil_div {a b} { return [expr {($a + $b - 1) / $b}] }
# -> dict frame records grid disparity set buffer (bytes), at MaxWidth x
# MaxHeight; each part rounded up to 4 KiB.
proc elas_hw::buffer_layout {p} {
  variable page
  set w [dict get $p max_width]
  set h [dict get $p max_height]
  set rs [expr {([dict get $p support_window] - 1) / 2}]
  set frame [round_up [expr {$w * $h * 4}] $page]
  set records [round_up [expr {(($w - 2 * $rs) * ($h - 2 * $rs) + 1) * 4}] $page]
  set grid [round_up [expr {[ceil_div $w 4] * [ceil_div $h 4] * [ceil_div [dict get $p num_disp] 64] * 8}] $page]
  set disparity [round_up [expr {$w * $h * 2}] $page]
  set set [expr {$frame + $records + $grid + $disparity}]
  return [dict create frame $frame records $records grid $grid disparity $disparity \
                      set $set sets 2 buffer [expr {2 * $set}]]
}
# CMA for every pair's buffer plus 64 MiB for the kernel's other users,
# rounded up to 16 MiB; in MiB.
proc elas_hw::cma_mib {p} {
  set need [expr {[dict get [buffer_layout $p] buffer] * [dict get $p pairs] + 64 * 1048576}]
  return [expr {[round_up $need [expr {16 * 1048576}]] / 1048576}]
}

source [file join [file dirname [info script]] writers.tcl]
