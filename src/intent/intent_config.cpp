#include "walkmate/intent/intent_config.hpp"

#include "intent/intent_fields.hpp"

namespace walkmate::intent {

std::string check(const IntentConfig& c) { return schema::check_fields(c, "intent"); }

}  // namespace walkmate::intent
