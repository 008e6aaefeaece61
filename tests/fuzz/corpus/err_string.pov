"unterminated string
