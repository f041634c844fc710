// elas_latency_pkg: the latency, in enabled cycles (pipeline steps), of
// every block whose latency a parent relies on, one function per block.
// Each block takes its own pipeline length from its function (a localparam
// its stage count is built from, or an elaboration-time check of the stages
// it writes out), and each parent sums the functions instead of restating
// numbers, so a changed block cannot leave a stale count in a parent.
// Yosys 0.23 subset (rtl/README.md): result assigned to the function name,
// no `return`; called as elas_latency_pkg::f(...) in localparams.
package elas_latency_pkg;
  // stereo_census: line_buffer, window_regs, census (1 each).
  function automatic int unsigned stereo_census_latency(input int unsigned window);
    stereo_census_latency = (window > 0) ? 3 : 0;
  endfunction

  // popcount_array: level A (XOR, or XOR + full adders in LUTs) and the
  // adder tree, clog2 of the level-A values per lane.
  function automatic int unsigned popcount_array_latency(input int unsigned width, input bit dsp_xor);
    popcount_array_latency = 1 + $clog2(dsp_xor ? width : (width + 2) / 3);
  endfunction

  // popcount_split: both groups at the DSP-XOR latency (any LutLanes).
  function automatic int unsigned popcount_split_latency(input int unsigned width);
    popcount_split_latency = popcount_array_latency(width, 1'b1);
  endfunction

  // min_tree: clog2(Lanes) comparator levels, LevelsPerStage per register.
  function automatic int unsigned min_tree_latency(input int unsigned lanes, input int unsigned levels_per_stage);
    min_tree_latency = ($clog2(lanes) + levels_per_stage - 1) / levels_per_stage;
  endfunction

  // second_min: the band mask (1) and a min tree over Lanes/Block block
  // minima and the 2 Block lanes of the window.
  function automatic int unsigned second_min_latency(input int unsigned lanes, input int unsigned block,
                                                     input int unsigned levels_per_stage);
    second_min_latency = 1 + ($clog2(lanes / block + 2 * block) + levels_per_stage - 1) / levels_per_stage;
  endfunction

  // lr_check: right-view accumulators, then the verdict.
  function automatic int unsigned lr_check_latency(input int unsigned num_disp);
    lr_check_latency = (num_disp > 0) ? 2 : 0;
  endfunction

  // support_matcher: shift register (1), popcount_array (LUT level A), the
  // right results of x - d1 final D + 1 steps after x's costs, lr_check.
  function automatic int unsigned support_matcher_latency(input int unsigned num_disp, input int unsigned bits);
    support_matcher_latency = 1 + popcount_array_latency(bits, 1'b0) + num_disp + 1 + lr_check_latency(num_disp);
  endfunction

  // consistency_window, redundancy_check (support F3).
  function automatic int unsigned consistency_window_latency(input int unsigned q);
    consistency_window_latency = (q > 0) ? 7 : 0;
  endfunction
  function automatic int unsigned redundancy_check_latency(input int unsigned dist_max);
    redundancy_check_latency = (dist_max > 0) ? 3 : 0;
  endfunction

  // support_core: head position -> record_packer input.
  function automatic int unsigned support_core_latency(input int unsigned window, input int unsigned num_disp,
                                                       input int unsigned q, input int unsigned dist_max);
    support_core_latency = stereo_census_latency(window) +
                           support_matcher_latency(num_disp, window * window - 1) +
                           consistency_window_latency(q) + redundancy_check_latency(dist_max);
  endfunction

  // dense_subpixel, median3x3 (dense F5).
  function automatic int unsigned dense_subpixel_latency(input int unsigned num_disp);
    dense_subpixel_latency = (num_disp > 0) ? 10 : 0;
  endfunction
  function automatic int unsigned median3x3_latency(input int unsigned data_width);
    median3x3_latency = (data_width > 0) ? 10 : 0;
  endfunction
endpackage
