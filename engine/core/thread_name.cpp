// Thread names; see thread_name.h.
#include "core/thread_name.h"

#include <pthread.h>

namespace ls {

void nameThisThread(const std::string& name) {
    pthread_setname_np(pthread_self(), name.substr(0, 15).c_str());
}

} // namespace ls
