// fromConfig: a stage's dynamic_reconfigure Config copied into its library parameter struct.
#pragma once

#include <boost/any.hpp>

#include <map>
#include <string>
#include <type_traits>

namespace kitchen_perception
{
/// Copies the values of a dynamic_reconfigure Config into a library parameter
/// struct by name (the struct's visit() lists its fields, named as in the .cfg).
template <class Config, class Params>
void fromConfig(const Config& config, Params& params)
{
  std::map<std::string, boost::any> values;
  for (const auto& description : Config::__getParamDescriptions__())
    description->getValue(config, values[description->name]);
  params.visit([&](const char* name, auto& field) {
    const auto it = values.find(name);
    if (it != values.end())
      field = boost::any_cast<std::decay_t<decltype(field)>>(it->second);
  });
}

/// The library parameter struct `Params` with the values of `config`.
template <class Params, class Config>
Params paramsFrom(const Config& config)
{
  Params params;
  fromConfig(config, params);
  return params;
}

}  // namespace kitchen_perception
