# A small JSON reader for the tests: objects -> dicts, arrays -> lists,
# strings (with \" \\ \n \/ escapes), numbers (integers, fractions,
# exponents: scripts/synth-estimate.sh writes percentages), true/false/null.
# Errors name the offset of bad input.
namespace eval json {}

proc json::parse {text} {
  set i 0
  set v [value $text i]
  skip $text i
  if {$i < [string length $text]} { error "json: trailing data at offset $i" }
  return $v
}
proc json::skip {t iv} {
  upvar 1 $iv i
  while {$i < [string length $t] && [string is space [string index $t $i]]} { incr i }
}
proc json::value {t iv} {
  upvar 1 $iv i
  skip $t i
  set c [string index $t $i]
  switch -- $c {
    "\{" {
      incr i
      set d [dict create]
      skip $t i
      if {[string index $t $i] eq "\}"} { incr i; return $d }
      while 1 {
        skip $t i
        if {[string index $t $i] ne "\""} { error "json: expected a key at offset $i" }
        set k [value $t i]
        skip $t i
        if {[string index $t $i] ne ":"} { error "json: expected ':' at offset $i" }
        incr i
        dict set d $k [value $t i]
        skip $t i
        set c [string index $t $i]
        incr i
        if {$c eq "\}"} { return $d }
        if {$c ne ","} { error "json: expected ',' or '\}' at offset [expr {$i - 1}]" }
      }
    }
    "\[" {
      incr i
      set l {}
      skip $t i
      if {[string index $t $i] eq "\]"} { incr i; return $l }
      while 1 {
        lappend l [value $t i]
        skip $t i
        set c [string index $t $i]
        incr i
        if {$c eq "\]"} { return $l }
        if {$c ne ","} { error "json: expected ',' or '\]' at offset [expr {$i - 1}]" }
      }
    }
    "\"" {
      set s ""
      incr i
      while {$i < [string length $t]} {
        set c [string index $t $i]
        if {$c eq "\""} { incr i; return $s }
        if {$c eq "\\"} {
          incr i
          set e [string index $t $i]
          switch -- $e { n { append s \n } t { append s \t } default { append s $e } }
        } else { append s $c }
        incr i
      }
      error "json: unterminated string"
    }
    default {
      if {[regexp -start $i {\A(-?[0-9]+(?:\.[0-9]+)?(?:[eE][-+]?[0-9]+)?)} $t -> num]} { incr i [string length $num]; return $num }
      foreach {w v} {true 1 false 0 null {}} {
        if {[string range $t $i [expr {$i + [string length $w] - 1}]] eq $w} { incr i [string length $w]; return $v }
      }
      error "json: unexpected '$c' at offset $i"
    }
  }
}
proc json::read_file {path} {
  set f [open $path r]
  set t [read $f]
  close $f
  return [parse $t]
}
