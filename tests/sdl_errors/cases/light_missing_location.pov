light_source { }
