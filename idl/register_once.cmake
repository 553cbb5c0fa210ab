# Run after fastddsgen (idl/CMakeLists.txt): makes the generated register<Name>Types() register
# the type objects once. fastddsgen 2.x calls it from every constructor of every generated type,
# and each call re-adds every type object to Fast DDS's factory (string-keyed maps, locks): 20 %
# of grf-world's CPU at 50 agents, measured with perf, for the poses and neighbours it builds
# each step. Arguments: -DFILE=<Name>TypeObject.cxx -DNAME=<Name>.
file(READ "${FILE}" text)
set(signature "void register${NAME}Types()\n{")
string(FIND "${text}" "${signature}" at)
if(at EQUAL -1)
  message(FATAL_ERROR "${FILE}: no 'void register${NAME}Types()' definition to make run-once (fastddsgen output changed?)")
endif()
string(REPLACE "${signature}" "static void register${NAME}TypesOnce()\n{" text "${text}")
string(APPEND text "
#include <mutex>

// Added by grf-swarm's idl/register_once.cmake: the generated constructors call this each time.
void register${NAME}Types()
{
    static std::once_flag once;
    std::call_once(once, register${NAME}TypesOnce);
}
")
file(WRITE "${FILE}" "${text}")
