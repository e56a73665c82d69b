garbage, not XML
