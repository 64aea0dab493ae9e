// Strict check of a nodelet's private parameters against its dynamic_reconfigure Config:
// dynamic_reconfigure itself ignores an unknown key, keeps the default for a value of the
// wrong type and clamps one out of range, all without a word, so a typo in a site file
// would silently run the stage with other parameters.
#pragma once

#include <boost/any.hpp>
#include <xmlrpcpp/XmlRpcValue.h>

#include <algorithm>
#include <string>
#include <vector>

namespace kitchen_diagnostics
{
/// The first problem of `params` (the private namespace as one XmlRpc struct, as
/// ros::param::get returns it), or "" when there is none: a key that is neither a Config
/// parameter nor one of `own_keys`, a value whose type does not match the parameter's (an
/// integer is fine for a double), a number outside the parameter's min..max. The problem
/// names the parameter as `where`/key. Not a struct (no parameters at all): "".
template <class Config>
std::string parameterProblem(XmlRpc::XmlRpcValue& params, const std::vector<std::string>& own_keys,
                             const std::string& where)
{
  if (params.getType() != XmlRpc::XmlRpcValue::TypeStruct)
    return "";
  const auto& descriptions = Config::__getParamDescriptions__();
  for (auto& [key, value] : params)
  {
    const std::string name = where + "/" + key;
    if (std::find(own_keys.begin(), own_keys.end(), key) != own_keys.end())
      continue;
    const auto description = std::find_if(descriptions.begin(), descriptions.end(),
                                           [&](const auto& d) { return d->name == key; });
    if (description == descriptions.end())
    {
      std::string known;
      for (const auto& d : descriptions)
        known += (known.empty() ? "" : ", ") + d->name;
      for (const std::string& k : own_keys)
        known += ", " + k;
      return name + ": unknown parameter (known: " + known + ")";
    }
    const std::string& type = (*description)->type;
    const auto t = value.getType();
    const bool is_number = t == XmlRpc::XmlRpcValue::TypeInt || t == XmlRpc::XmlRpcValue::TypeDouble;
    const bool type_ok = (type == "int" && t == XmlRpc::XmlRpcValue::TypeInt) || (type == "double" && is_number) ||
                         (type == "bool" && t == XmlRpc::XmlRpcValue::TypeBoolean) ||
                         (type == "str" && t == XmlRpc::XmlRpcValue::TypeString);
    if (!type_ok)
      return name + ": must be " + (type == "int" ? "an integer" : type == "double" ? "a number" : type == "bool" ? "true or false" : "a string");
    if (!is_number)
      continue;
    const double v = t == XmlRpc::XmlRpcValue::TypeInt ? static_cast<int>(value) : static_cast<double>(value);
    boost::any lo, hi;
    (*description)->getValue(Config::__getMin__(), lo);
    (*description)->getValue(Config::__getMax__(), hi);
    const double min = type == "int" ? boost::any_cast<int>(lo) : boost::any_cast<double>(lo);
    const double max = type == "int" ? boost::any_cast<int>(hi) : boost::any_cast<double>(hi);
    if (!(v >= min && v <= max))
      return name + ": " + std::to_string(v) + " is outside " + std::to_string(min) + " .. " + std::to_string(max);
  }
  return "";
}

}  // namespace kitchen_diagnostics
