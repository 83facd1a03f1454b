# Worst-case stack depth from a root function in GCC's -fcallgraph-info=su
# output (.ci, VCG format): the largest sum of static frame sizes along any
# call path from ROOT. Callees without a frame size (functions in other
# objects: the C library's sinf, atan2f, ...) are listed as external.
#   awk -v ROOT=chutedyn_core_step -f worst_stack.awk file.ci
# Prints: "<bytes> <dynamic: yes|no> <external callees, comma-separated>"
/^node:/ {
  title = $0; sub(/.*title: "/, "", title); sub(/".*/, "", title)
  bytes = -1
  if (match($0, /[0-9]+ bytes \((static|dynamic|dynamic,bounded)\)/)) {
    text = substr($0, RSTART, RLENGTH)
    split(text, parts, " ")
    bytes = parts[1] + 0
    if (text ~ /dynamic/) dynamic[title] = 1
  }
  frame[title] = bytes
}
/^edge:/ {
  src = $0; sub(/.*sourcename: "/, "", src); sub(/".*/, "", src)
  dst = $0; sub(/.*targetname: "/, "", dst); sub(/".*/, "", dst)
  n = ++count[src]
  callee[src, n] = dst
}
function depth(f,    best, i, d) {
  if (f in memo) return memo[f]
  if (f in visiting) { recursive = 1; return 0 }
  visiting[f] = 1
  if (frame[f] < 0 || !(f in frame)) { external[f] = 1; delete visiting[f]; memo[f] = 0; return 0 }
  if (f in dynamic) any_dynamic = 1
  best = 0
  for (i = 1; i <= count[f]; ++i) {
    d = depth(callee[f, i])
    if (d > best) best = d
  }
  delete visiting[f]
  memo[f] = frame[f] + best
  return memo[f]
}
END {
  if (!(ROOT in frame)) { print "root " ROOT " not found" > "/dev/stderr"; exit 1 }
  total = depth(ROOT)
  list = ""
  for (e in external) list = list (list == "" ? "" : ",") e
  print total, (any_dynamic || recursive) ? "yes" : "no", list
}
