# The device-tree fragment compiles and says what the address map says.
# Generates the files for the given options (scripts/hw/gen-hw.tcl), includes
# system-user.dtsi after a minimal Zynq-7000 skeleton (dt/board.dts),
# preprocesses with cpp -nostdinc -undef -D__DTS__ -x assembler-with-cpp,
# compiles with dtc -I dts -O dtb (any warning fails), decompiles the blob
# and compares every node with address_map.json: generic-uio nodes named
# after the devices with their reg windows and interrupts (IRQ_F2P index i
# -> <0 29+i 4> for i < 8, <0 52+i-8 4> for 8..15, parent the GIC), the
# u-dma-buf nodes with the sizes of the board contract recomputed here,
# bootargs (uio_pdrv_genirq.of_id, cma), fclk-enable and the include of
# PetaLinux's system-conf.dtsi (a stand-in in dt/).
# Usage: tclsh check-dtsi.tcl WORKDIR [-corrupt irq|reg|size|syntax] [gen-hw options]
#   -corrupt: edit the generated fragment first; the check then passes only
#             if it catches the edit (shows that the comparison can fail).
# A missing cpp or dtc is a failure under CI=true, otherwise a skip (77).

set here [file dirname [file normalize [info script]]]
set root [file normalize [file join $here .. ..]]
source [file join $here json.tcl]
set argv [lassign $argv work]
set corrupt ""
if {[lindex $argv 0] eq "-corrupt"} { set argv [lassign $argv - corrupt] }
file delete -force $work
file mkdir $work

foreach tool {cpp dtc} {
  if {[auto_execok $tool] eq ""} {
    if {[info exists env(CI)] && $env(CI) eq "true"} {
      puts "check-dtsi: FAIL: $tool not found (install device-tree-compiler / cpp: scripts/install-deps.sh)"
      exit 1
    }
    puts "check-dtsi: SKIP: $tool not found (scripts/install-deps.sh installs it)"
    exit 77
  }
}

exec [info nameofexecutable] [file join $root scripts hw gen-hw.tcl] -out $work {*}$argv
set map [json::read_file [file join $work hw address_map.json]]
if {$corrupt ne ""} {
  set frag [file join $work petalinux system-user.dtsi]
  set f [open $frag r]; set text [read $f]; close $f
  set edits {irq {{interrupts = <0 31 4>;} {interrupts = <0 63 4>;}} reg {{reg = <0x43c10000 0x10000>;} {reg = <0x43c10000 0x1000>;}}
             size {{size = <0x0} {size = <0x1}} syntax {{compatible = "generic-uio";} {compatible = "generic-uio"}}}
  lassign [dict get $edits $corrupt] from to
  set at [string first $from $text]
  if {$at < 0} { puts "check-dtsi: FAIL: -corrupt $corrupt: '$from' not in the fragment"; exit 1 }
  set text [string replace $text $at [expr {$at + [string length $from] - 1}] $to]
  set f [open $frag w]; puts -nonewline $f $text; close $f
}
proc finish {errs pairs ok} {
  global corrupt
  if {$corrupt ne ""} {
    if {[llength $errs]} { puts "check-dtsi: ok: -corrupt $corrupt caught: [lindex [split [lindex $errs 0] \n] 0]"; exit 0 }
    puts "check-dtsi: FAIL: -corrupt $corrupt was not caught"
    exit 1
  }
  if {[llength $errs]} {
    puts "check-dtsi: FAIL ($pairs pair(s)):"
    foreach e $errs { puts "  $e" }
    exit 1
  }
  puts "check-dtsi: ok: $ok"
  exit 0
}
set pp [file join $work board.pp.dts]
exec cpp -nostdinc -undef -D__DTS__ -x assembler-with-cpp -I [file join $here dt] -I [file join $work petalinux] \
  [file join $here dt board.dts] -o $pp
set dtb [file join $work board.dtb]
if {[catch {exec dtc -i [file join $here dt] -i [file join $work petalinux] -I dts -O dtb -o $dtb $pp 2>@1} msg opts] || $msg ne ""} {
  finish [list "dtc: $msg"] ? ""
}
set dts [exec dtc -I dtb -O dts $dtb 2>@1]

# ---- the decompiled tree: path -> {prop value} ---------------------------------
set tree [dict create]
set path {}
foreach line [split $dts \n] {
  set line [string trim $line]
  if {[regexp {^([^ ]+) \{$} $line -> name]} {
    lappend path [expr {$name eq "/" ? "" : $name}]
    dict set tree [join $path /] {}
  } elseif {$line eq "\};"} {
    set path [lrange $path 0 end-1]
  } elseif {[regexp {^([^ =]+) = (.*);$} $line -> prop value]} {
    if {[regexp {^<(.*)>$} $value -> cells]} {
      set v {}
      foreach c $cells { lappend v [expr {$c}] }
    } elseif {[regexp {^"(.*)"$} $value -> s]} { set v $s } else { set v $value }
    dict set tree [join $path /] $prop $v
  } elseif {[regexp {^([^ =]+);$} $line -> prop]} {
    dict set tree [join $path /] $prop 1
  }
}
proc prop {tree node name} {
  if {![dict exists $tree $node $name]} { return "<missing>" }
  return [dict get $tree $node $name]
}

set errs {}
set p [dict get $map params]
set pairs [dict get $p pairs]
set gic [dict keys [dict filter $tree script {k v} {expr {[dict exists $v interrupt-controller]}}]]
if {[llength $gic] != 1} { lappend errs "expected one interrupt controller, found {$gic}" }
set gic_phandle [prop $tree [lindex $gic 0] phandle]

# every device a generic-uio node under the bus, name = UIO name
set uio {}
dict for {node props} $tree {
  if {[dict exists $props compatible] && [dict get $props compatible] eq "generic-uio"} { lappend uio $node }
}
if {[llength $uio] != [llength [dict get $map devices]]} {
  lappend errs "[llength $uio] generic-uio nodes, the address map has [llength [dict get $map devices]] devices"
}
foreach d [dict get $map devices] {
  set node [format /axi/%s@%x [dict get $d name] [dict get $d base]]
  if {![dict exists $tree $node]} { lappend errs "no node $node"; continue }
  set reg [prop $tree $node reg]
  if {$reg ne [list [dict get $d base] [dict get $d size]]} { lappend errs "$node reg {$reg}, the map says [dict get $d base] [dict get $d size]" }
  set i [dict get $d irq]
  set spi [expr {$i < 8 ? 29 + $i : 52 + $i - 8}]
  if {$i < 0 || $i > 15} { lappend errs "$node IRQ_F2P index $i outside 0..15" }
  if {[prop $tree $node interrupts] ne [list 0 $spi 4]} { lappend errs "$node interrupts {[prop $tree $node interrupts]}, IRQ_F2P\[$i\] is <0 $spi 4>" }
  if {[prop $tree $node interrupt-parent] ne $gic_phandle} { lappend errs "$node interrupt-parent is not the GIC" }
}
# the UIO interrupt of each device is the contract's line
foreach q [dict get $map interrupts] {
  if {[dict get $q uio] eq ""} continue
  set dev [lindex [split [dict get $q source] /] 0]
  if {$dev ne [dict get $q uio]} { lappend errs "IRQ [dict get $q index] ([dict get $q source]) carried by node [dict get $q uio]" }
}

# u-dma-buf: sizes of the board contract, recomputed
set w [dict get $p max_width]
set h [dict get $p max_height]
set rs [expr {([dict get $p support_window] - 1) / 2}]
proc r4k {n} { return [expr {($n + 4095) / 4096 * 4096}] }
set set [expr {[r4k [expr {$w * $h * 4}]] + [r4k [expr {(($w - 2 * $rs) * ($h - 2 * $rs) + 1) * 4}]] +
              [r4k [expr {(($w + 3) / 4) * (($h + 3) / 4) * (([dict get $p num_disp] + 63) / 64) * 8}]] + [r4k [expr {$w * $h * 2}]]}]
set total 0
for {set k 0} {$k < $pairs} {incr k} {
  set node /elas_buf$k
  if {[prop $tree $node compatible] ne "ikwzm,u-dma-buf"} { lappend errs "$node is not a u-dma-buf"; continue }
  if {[prop $tree $node device-name] ne "elas_buf$k"} { lappend errs "$node device-name [prop $tree $node device-name]" }
  if {[prop $tree $node size] != 2 * $set} { lappend errs "$node size [prop $tree $node size], two sets of $set bytes are [expr {2 * $set}]" }
  set b [lindex [dict get $map buffers] $k]
  if {[dict get $b size] != [prop $tree $node size]} { lappend errs "$node size differs from the address map" }
  incr total [expr {2 * $set}]
}
set boot [prop $tree /chosen bootargs]
if {[string first uio_pdrv_genirq.of_id=generic-uio $boot] < 0} { lappend errs "bootargs lack uio_pdrv_genirq.of_id=generic-uio: $boot" }
if {![regexp {cma=(\d+)M} $boot -> cma] || $cma * 1048576 < $total + 32 * 1048576 || $cma != [dict get $map cma_mib]} {
  lappend errs "bootargs cma ([expr {[info exists cma] ? $cma : "none"}] MiB) does not cover the buffers ($total bytes) or differs from the map"
}
if {[prop $tree /chosen stdout-path] eq "<missing>"} { lappend errs "system-conf.dtsi (PetaLinux's) is not included" }
if {[prop $tree /axi/slcr@f8000000/clkc@100 fclk-enable] ne 1} { lappend errs "FCLK_CLK0 not kept enabled (fclk-enable)" }

finish $errs $pairs "$pairs pair(s), [llength $uio] generic-uio nodes, $pairs u-dma-buf of [expr {2 * $set}] bytes, cma [dict get $map cma_mib]M, dtc clean"
