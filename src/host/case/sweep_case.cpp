#include "host/case/sweep_case.hpp"

#include <filesystem>
#include <set>

namespace shipslosh::config {

SweepCase load_sweep_case(const std::string& path, const std::vector<std::string>& overrides) {
  CaseDocument doc = CaseDocument::load(path);
  for (const auto& o : overrides)
    doc.apply_override(o);
  SweepCase c;
  c.source = path;
  Section root(doc, doc.root(), "");
  root.text("job", std::string("sweep"), {"sweep"});
  c.title = root.text("title", std::string("sweep"));
  {
    const std::string name = root.text("case");
    c.base_file = (!name.empty() && name[0] == '/') ? name : doc.directory() + "/" + name;
    if (!std::filesystem::exists(c.base_file))
      root.fail("case", "no such file: " + c.base_file);
    const CaseDocument base = CaseDocument::load(c.base_file);
    Section base_root(base, base.root(), "");
    if (base_root.text("job", std::string("run")) != "run")
      root.fail("case", "must be a `run` case (job: run); sweeps of other jobs are not supported");
  }
  c.zip = root.text("combine", std::string("grid"), {"grid", "zip"}) == "zip";
  std::set<std::string> keys;
  for (Section& p : root.list("parameters")) {
    SweepParameter sp;
    sp.key = p.text("key");
    if (sp.key.empty() || sp.key.find('=') != std::string::npos)
      p.fail("key", "must be a key path such as tanks.0.filling");
    if (!keys.insert(sp.key).second)
      p.fail("key", "'" + sp.key + "' is varied twice");
    for (auto& [text, where] : p.value_texts("values")) {
      sp.values.push_back(text);
      sp.where.push_back(where);
    }
    p.finish();
    c.parameters.push_back(std::move(sp));
  }
  if (c.parameters.empty())
    root.fail("parameters", "needs at least one {key, values}");
  root.finish();

  // The points: a grid (odometer order, last parameter fastest) or zipped lists.
  std::size_t count = 1;
  if (c.zip) {
    count = c.parameters[0].values.size();
    for (std::size_t i = 1; i < c.parameters.size(); ++i)
      if (c.parameters[i].values.size() != count)
        throw InputError(c.parameters[i].where[0], "parameters." + std::to_string(i) + ".values",
                         "combine: zip needs lists of one length (" + std::to_string(count) +
                             " above, " + std::to_string(c.parameters[i].values.size()) + " here)");
  } else {
    for (const auto& p : c.parameters) {
      count *= p.values.size();
      if (count > 100000)
        throw InputError(p.where[0], "parameters", "the grid has more than 100000 points");
    }
  }
  for (std::size_t k = 0; k < count; ++k) {
    SweepPoint point;
    std::vector<std::string> assignments;
    std::vector<std::size_t> index(c.parameters.size());
    std::size_t rest = k;
    for (std::size_t i = c.parameters.size(); i-- > 0;) {
      const auto& p = c.parameters[i];
      index[i] = c.zip ? k : rest % p.values.size();
      if (!c.zip)
        rest /= p.values.size();
    }
    for (std::size_t i = 0; i < c.parameters.size(); ++i) {
      point.values.push_back(c.parameters[i].values[index[i]]);
      assignments.push_back(c.parameters[i].key + "=" + point.values.back());
    }
    try {
      point.run = load_run_case(c.base_file, assignments);
    } catch (const InputError& e) {
      // Point at the value the run case refused (or, when the trouble is elsewhere in the run
      // case, at the point's last value) and say which point it was.
      std::size_t culprit = c.parameters.size() - 1;
      for (std::size_t i = 0; i < c.parameters.size(); ++i) {
        const std::string& key = c.parameters[i].key;
        if (e.key_path() == key || e.key_path().rfind(key + ".", 0) == 0)
          culprit = i;
      }
      std::string label, message = e.what();
      for (const auto& a : assignments)
        label += (label.empty() ? "" : ", ") + a;
      const std::string from_override = "command line (--set ";
      for (std::size_t at; (at = message.find(from_override)) != std::string::npos;)
        message.replace(at, from_override.size(), "(");
      throw InputError(c.parameters[culprit].where[index[culprit]],
                       "parameters." + std::to_string(culprit) + ".values." +
                           std::to_string(index[culprit]),
                       "sweep point " + std::to_string(k) + " (" + label +
                           ") is not a valid run case: " + message);
    }
    c.points.push_back(std::move(point));
  }
  c.yaml = YAML::Dump(doc.root());
  return c;
}

} // namespace shipslosh::config
