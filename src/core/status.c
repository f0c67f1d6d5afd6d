/* Status codes: messages and keys (X-macro list in maglev/status.h). */
#include "maglev/status.h"

const char* mg_strerror(int status) {
  switch (status) {
#define MG_STATUS_MSG(name, value, key, msg) \
  case name:                                 \
    return msg;
    MG_STATUS_LIST(MG_STATUS_MSG)
#undef MG_STATUS_MSG
  }
  return "unknown status";
}

const char* mg_status_key(int status) {
  switch (status) {
#define MG_STATUS_KEY(name, value, key, msg) \
  case name:                                 \
    return key;
    MG_STATUS_LIST(MG_STATUS_KEY)
#undef MG_STATUS_KEY
  }
  return "unknown";
}
